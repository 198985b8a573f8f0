#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hycar::maps {

// Builds a DXF drawing in memory and writes it as one AutoCAD 2000 (AC1015) file, or R12
// (AC1009), through dxflib. A DXF file must declare its layers, styles and blocks before the
// entities that use them, while a generator naturally draws first; buffering the drawing lets the
// tables be derived from what was drawn when the file is saved. Coordinates are in drawing units
// (the unit $INSUNITS names) and angles in degrees, as DXF stores them.
class DxfWriter {
 public:
  struct Vertex {
    double x = 0;
    double y = 0;
    // tan(included angle / 4) of the arc from this vertex to the next; 0 is a straight segment,
    // positive bends counter-clockwise.
    double bulge = 0;
  };

  // R12 files have no MTEXT, HATCH, LWPOLYLINE or block records; they are what older CAD
  // programs, and many plans in the wild, still write.
  enum class Version { R2000, R12 };

  // insunits is the $INSUNITS code (0 unitless, 1 inch, 2 foot, 4 mm, 5 cm, 6 m); a negative
  // value leaves the variable out, as files from older CAD programs do. A non-empty codepage is
  // written as $DWGCODEPAGE ("ANSI_932"); names and texts are written as the bytes given, so
  // that a drawing in that code page can be made.
  explicit DxfWriter(int insunits, Version version = Version::R2000, std::string codepage = {});

  // Layers used but never added are written with color 7 (white/black).
  void add_layer(const std::string& name, int color);
  // "Standard" is always present. Text may name a style that was never added: real drawings do,
  // and readers fall back to the default style.
  void add_text_style(const std::string& name);

  void line(const std::string& layer, double x0, double y0, double x1, double y1);
  // Written as LWPOLYLINE.
  void polyline(const std::string& layer, std::vector<Vertex> pts, bool closed);
  // Written as the pre-R13 POLYLINE/VERTEX/SEQEND sequence, which many drawings still hold. dxflib
  // writes it in its R12 form, without R2000 subclass markers; GDAL, dxflib and ezdxf read it.
  void polyline2d(const std::string& layer, std::vector<Vertex> pts, bool closed);
  // Counter-clockwise from start_deg to end_deg.
  void arc(const std::string& layer, double cx, double cy, double r, double start_deg,
           double end_deg);
  void circle(const std::string& layer, double cx, double cy, double r);
  // (x, y) is the left end of the baseline.
  void text(const std::string& layer, double x, double y, double height, const std::string& text,
            const std::string& style = "Standard");
  // (x, y) is the top-left corner of the paragraph.
  void mtext(const std::string& layer, double x, double y, double height, const std::string& text);
  void insert(const std::string& layer, const std::string& block, double x, double y, double sx,
              double sy, double rot_deg);
  // A solid fill whose single boundary loop is the axis-aligned rectangle.
  void hatch_rectangle(const std::string& layer, double x0, double y0, double x1, double y1);
  void point(const std::string& layer, double x, double y);
  // SOLID or 3DFACE covering the axis-aligned rectangle, as plans fill wall poche or carry
  // faces from a 3D model.
  enum class Fill { Solid, Face3d };
  void fill_rectangle(const std::string& layer, Fill fill, double x0, double y0, double x1,
                      double y1);
  // No DIMENSION entity: dxflib writes it without the anonymous block holding its rendered
  // geometry, which strict readers (ezdxf's audit) discard. Draw dimensions as lines and text.

  // Entities drawn between begin_block and end_block belong to the block; blocks cannot be
  // opened inside blocks, but may insert other blocks.
  void begin_block(const std::string& name, double base_x, double base_y);
  void end_block();

  // Writes the whole document atomically. Throws std::logic_error for a drawing that is not
  // complete (an open block, an insert of an undefined block, blocks inserting themselves) and
  // InputError when the file cannot be written.
  void save(const std::filesystem::path& path) const;

 private:
  struct Line {
    std::string layer;
    double x0, y0, x1, y1;
  };
  struct Polyline {
    std::string layer;
    std::vector<Vertex> pts;
    bool closed;
    bool old_style;
  };
  struct Arc {
    std::string layer;
    double cx, cy, r, start_deg, end_deg;
  };
  struct Circle {
    std::string layer;
    double cx, cy, r;
  };
  struct Text {
    std::string layer;
    double x, y, height;
    std::string text, style;
    bool multiline;
  };
  struct Insert {
    std::string layer, block;
    double x, y, sx, sy, rot_deg;
  };
  struct Hatch {
    std::string layer;
    double x0, y0, x1, y1;
  };
  struct Point {
    std::string layer;
    double x, y;
  };
  struct FilledRect {
    std::string layer;
    Fill fill;
    double x0, y0, x1, y1;
  };
  using Entity = std::variant<Line, Polyline, Arc, Circle, Text, Insert, Hatch, Point, FilledRect>;

  struct Layer {
    std::string name;
    int color;
  };
  struct Block {
    std::string name;
    double base_x, base_y;
    std::vector<Entity> entities;
  };

  // Defined beside save(); nested so that it can name the entity types.
  struct EntityWriter;

  void add(Entity entity);
  std::vector<Layer> all_layers() const;
  std::vector<const Block*> blocks_in_dependency_order() const;

  void check_version(const Entity& e) const;

  int insunits_;
  Version version_;
  std::string codepage_;
  std::vector<Layer> layers_;
  std::vector<std::string> used_layers_;  // in order of first use, for deterministic tables
  std::vector<std::string> styles_;
  std::vector<Block> blocks_;
  std::vector<Entity> entities_;
  std::optional<std::size_t> open_block_;
};

}  // namespace hycar::maps
