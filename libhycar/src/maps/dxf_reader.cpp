#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <type_traits>
#include <unordered_map>
#include <variant>

#include "hycar/core/input_error.h"
#include "hycar/maps/axis_grids.h"
#include "hycar/maps/building_outline.h"
#include "hycar/maps/door_symbols.h"
#include "hycar/maps/drawing_text.h"
#include "hycar/maps/drawing_views.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/layer_roles.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/units_guess.h"
#include "hycar/maps/wall_continuations.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;

constexpr double kPi = 3.14159265358979323846;
double deg2rad(double d) {
  return d * kPi / 180.0;
}

// Raw entities as dxflib reports them, in drawing units and object coordinates, kept until the
// blocks they may belong to are known.
struct RawVertex {
  double x, y, bulge;
};
struct RawLine {
  TPoint2D a, b;
};
struct RawPolyline {
  std::vector<RawVertex> vertices;
  bool closed = false;
};
struct RawArc {
  TPoint2D c;
  double r, a0_deg, a1_deg;
};
struct RawCircle {
  TPoint2D c;
  double r;
};
struct RawText {
  TPoint2D p;
  std::string text;
  bool multiline = false;  // MTEXT
};
struct RawInsert {
  std::string block;
  TPoint2D p;
  double sx, sy, angle_deg;
  int cols, rows;
  double col_spacing, row_spacing;
};
struct RawHatch {
  std::vector<RawPolyline> loops;
};
// Entities never converted (points, faces, solids, dimensions), kept to tell what a layer holds.
struct RawOther {
  const char* type;
};
using RawGeometry =
    std::variant<RawLine, RawPolyline, RawArc, RawCircle, RawText, RawInsert, RawHatch, RawOther>;
struct RawEntity {
  std::string layer;
  int line = 0;
  RawGeometry geometry;
};
struct Block {
  TPoint2D base;
  std::vector<RawEntity> entities;
};

// Strips the inline formatting codes MTEXT carries ({\fArial|b0;...}, \P line breaks, ...), so
// that a room name reads as typed.
std::string plain_mtext(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '{' || c == '}')
      continue;
    if (c == '\\' && i + 1 < s.size()) {
      const char code = s[i + 1];
      if (code == 'P' || code == 'p' || code == '~') {
        out += ' ';
        ++i;
      } else if (code == '\\' || code == '{' || code == '}') {
        out += code;
        ++i;
      } else {
        const auto semi = s.find(';', i);
        i = semi == std::string::npos ? s.size() : semi;
      }
      continue;
    }
    out += c;
  }
  const auto b = out.find_first_not_of(' ');
  return b == std::string::npos ? std::string{} : out.substr(b, out.find_last_not_of(' ') - b + 1);
}

class Collector final : public DL_CreationAdapter {
 public:
  std::vector<RawEntity> model;
  std::map<std::string, Block> blocks;
  std::optional<int> insunits;
  std::string codepage;  // $DWGCODEPAGE
  std::map<std::string, int> counts;
  long pairs = 0;

  void processCodeValuePair(unsigned int, const std::string&) override { ++pairs; }
  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS")
      insunits = value;
  }
  void setVariableString(const std::string& key, const std::string& value, int) override {
    if (key == "$DWGCODEPAGE")
      codepage = value;
  }

  void addBlock(const DL_BlockData& d) override {
    close_polyline();
    current_block_ = printable(d.name);
    blocks[*current_block_].base = {d.bpx, d.bpy};
  }
  void endBlock() override {
    close_polyline();
    current_block_.reset();
  }

  void addLine(const DL_LineData& d) override {
    add("LINE", RawLine{xy(d.x1, d.y1), xy(d.x2, d.y2)});
  }
  void addArc(const DL_ArcData& d) override {
    double a0 = d.angle1, a1 = d.angle2;
    if (mirrored()) {
      // An arc in a mirrored object coordinate system runs the other way round in the plane.
      a0 = 180.0 - d.angle2;
      a1 = 180.0 - d.angle1;
    }
    add("ARC", RawArc{xy(d.cx, d.cy), d.radius, a0, a1});
  }
  void addCircle(const DL_CircleData& d) override {
    add("CIRCLE", RawCircle{xy(d.cx, d.cy), d.radius});
  }
  void addPolyline(const DL_PolylineData& d) override {
    close_polyline();
    polyline_ = RawEntity{layer(), line(), RawPolyline{{}, (d.flags & 1) != 0}};
    polyline_mirrored_ = mirrored();
    ++counts["POLYLINE"];
  }
  void addVertex(const DL_VertexData& d) override {
    if (!polyline_)
      return;
    auto& pl = std::get<RawPolyline>(polyline_->geometry);
    const double sign = polyline_mirrored_ ? -1.0 : 1.0;
    pl.vertices.push_back({sign * d.x, d.y, sign * d.bulge});
  }
  void endSequence() override { close_polyline(); }
  void endEntity() override {}

  void addText(const DL_TextData& d) override {
    // dxflib gives NaN for an alignment point the file leaves out; the insertion point stands in
    // for it (fuzz_dxf's finding: the NaN reached CGAL as a label's position, and its exact
    // arithmetic raised SIGFPE).
    const bool aligned = (d.hJustification != 0 || d.vJustification != 0) && std::isfinite(d.apx) &&
                         std::isfinite(d.apy);
    add("TEXT", RawText{aligned ? xy(d.apx, d.apy) : xy(d.ipx, d.ipy), printable(d.text)});
  }
  void addMTextChunk(const std::string& text) override { mtext_chunks_ += text; }
  void addMText(const DL_MTextData& d) override {
    add("MTEXT", RawText{xy(d.ipx, d.ipy), printable(plain_mtext(mtext_chunks_ + d.text)), true});
    mtext_chunks_.clear();
  }
  void addInsert(const DL_InsertData& d) override {
    add("INSERT", RawInsert{printable(d.name), xy(d.ipx, d.ipy), d.sx, d.sy, d.angle,
                            std::max(1, d.cols), std::max(1, d.rows), d.colSp, d.rowSp});
  }
  void addHatch(const DL_HatchData&) override {
    add("HATCH", RawHatch{});
    hatch_ = &std::get<RawHatch>(target().back().geometry);
  }
  void addHatchLoop(const DL_HatchLoopData&) override {
    if (hatch_)
      hatch_->loops.push_back({{}, true});
  }
  void addHatchEdge(const DL_HatchEdgeData& e) override {
    if (!hatch_ || hatch_->loops.empty())
      return;
    auto& v = hatch_->loops.back().vertices;
    if (!e.vertices.empty()) {
      for (const auto& p : e.vertices) {
        if (p.size() >= 2)
          v.push_back({p[0], p[1], p.size() >= 3 ? p[2] : 0.0});
      }
    } else if (e.type == 1) {
      v.push_back({e.x1, e.y1, 0.0});
    } else if (e.type == 2) {
      const double a0 = e.ccw ? e.angle1 : -e.angle1;
      v.push_back({e.cx + e.radius * std::cos(a0), e.cy + e.radius * std::sin(a0), 0.0});
    }
  }

  void addPoint(const DL_PointData&) override { other("POINT"); }
  void add3dFace(const DL_3dFaceData&) override { other("3DFACE"); }
  void addSolid(const DL_SolidData&) override { other("SOLID"); }
  void addTrace(const DL_TraceData&) override { other("TRACE"); }
  void addLeader(const DL_LeaderData&) override { other("LEADER"); }
  void addDimAlign(const DL_DimensionData&, const DL_DimAlignedData&) override { dimension(); }
  void addDimLinear(const DL_DimensionData&, const DL_DimLinearData&) override { dimension(); }
  void addDimRadial(const DL_DimensionData&, const DL_DimRadialData&) override { dimension(); }
  void addDimDiametric(const DL_DimensionData&, const DL_DimDiametricData&) override {
    dimension();
  }
  void addDimAngular(const DL_DimensionData&, const DL_DimAngular2LData&) override { dimension(); }
  void addDimAngular3P(const DL_DimensionData&, const DL_DimAngular3PData&) override {
    dimension();
  }
  void addDimOrdinate(const DL_DimensionData&, const DL_DimOrdinateData&) override { dimension(); }

  void finish() { close_polyline(); }

 private:
  bool mirrored() {
    const DL_Extrusion* e = getExtrusion();
    return e != nullptr && e->getDirection()[2] < 0;
  }
  TPoint2D xy(double x, double y) { return {mirrored() ? -x : x, y}; }
  std::string layer() { return printable(getAttributes().getLayer()); }
  // Names repeat on every entity: each is decoded once. The header, and with it the code page,
  // comes before any entity in a DXF file.
  const std::string& printable(const std::string& raw) {
    if (!text_)
      text_.emplace(codepage);
    auto it = printable_.find(raw);
    if (it == printable_.end())
      it = printable_.emplace(raw, text_->printable(raw)).first;
    return it->second;
  }
  int line() const { return static_cast<int>(pairs * 2); }
  void other(const char* type) { add(type, RawOther{type}); }
  void dimension() { other("DIMENSION"); }
  std::vector<RawEntity>& target() {
    return current_block_ ? blocks[*current_block_].entities : model;
  }
  void add(const char* type, RawGeometry g) {
    close_polyline();
    hatch_ = nullptr;
    ++counts[type];
    target().push_back({layer(), line(), std::move(g)});
  }
  void close_polyline() {
    if (!polyline_)
      return;
    target().push_back(std::move(*polyline_));
    polyline_.reset();
  }

  std::optional<std::string> current_block_;
  std::optional<RawEntity> polyline_;
  bool polyline_mirrored_ = false;
  RawHatch* hatch_ = nullptr;
  std::string mtext_chunks_;
  std::optional<DrawingText> text_;
  std::unordered_map<std::string, std::string> printable_;
};

// Checks the framing every ASCII DXF has, so that an empty, foreign, binary or cut-off file is
// named for what it is instead of yielding an empty drawing.
void check_framing(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError({.file = file}, "file does not exist");
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError({.file = file}, "is a directory, not a DXF file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError({.file = file}, "file cannot be read");
  std::string head(22, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("AutoCAD Binary DXF", 0) == 0) {
    throw InputError({.file = file}, "binary DXF is not supported; save the drawing as ASCII DXF");
  }
  in.clear();
  in.seekg(0);
  std::vector<std::string> pairs;  // code and value of the first pair, then the last pair
  std::string code, value, last_code, last_value;
  int line_no = 0, first_line = 0;
  bool first = true;
  while (std::getline(in, code)) {
    ++line_no;
    auto trim = [](std::string& s) {
      s.erase(0, s.find_first_not_of(" \t\r"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
    };
    trim(code);
    if (first && code.empty())
      continue;
    if (!std::getline(in, value)) {
      value = "";
    } else {
      ++line_no;
    }
    trim(value);
    if (first) {
      if (code == "999")
        continue;  // leading comments are allowed
      first = false;
      first_line = line_no - 1;
      if (code != "0" || value != "SECTION") {
        throw InputError({.file = file, .line = first_line},
                         "not a DXF file (expected group '0' / 'SECTION', found '" +
                             code.substr(0, 20) + "' / '" + value.substr(0, 20) + "')");
      }
    }
    if (!code.empty()) {
      last_code = code;
      last_value = value;
    }
  }
  if (first)
    throw InputError({.file = file}, "file is empty");
  if (last_code != "0" || last_value != "EOF") {
    throw InputError({.file = file, .line = line_no},
                     "truncated DXF: the file ends without the '0' / 'EOF' marker");
  }
}

enum class Role { Ignore, Door, Obstacle, Label, Region, Centerline, Wall, Unassigned };

// Texts are labels or nothing; other entities take their layer's geometry role.
Role role_of(const std::string& layer, bool text, const DxfOptions& o) {
  if (text) {
    if (labels_by_pattern(layer, o))
      return Role::Label;
    return layer_matches(layer, o.ignore_layers) ? Role::Ignore : Role::Unassigned;
  }
  switch (geometry_role_by_pattern(layer, o)) {
    case GeometryRole::Ignore:
      return Role::Ignore;
    case GeometryRole::Door:
      return Role::Door;
    case GeometryRole::Obstacle:
      return Role::Obstacle;
    case GeometryRole::Region:
      return Role::Region;
    case GeometryRole::Centerline:
      return Role::Centerline;
    case GeometryRole::Wall:
      return Role::Wall;
    case GeometryRole::Unassigned:
      break;
  }
  return Role::Unassigned;
}

// The layer an entity counts on: entities drawn on layer 0 inside a block take the layer of
// the INSERT that places them.
const std::string& effective_layer(const RawEntity& e, const std::string& parent_layer) {
  return (e.layer == "0" && !parent_layer.empty()) ? parent_layer : e.layer;
}

// What each layer holds, blocks expanded as the Expander will expand them; a block nesting
// deeper than max_block_depth is left to the Expander to refuse.
void count_layers(const Collector& c, const std::vector<RawEntity>& entities,
                  const std::string& parent_layer, int depth, int max_depth,
                  std::map<std::string, LayerContent>& out) {
  for (const RawEntity& e : entities) {
    const std::string& layer = effective_layer(e, parent_layer);
    if (const auto* ins = std::get_if<RawInsert>(&e.geometry)) {
      const auto it = c.blocks.find(ins->block);
      if (it != c.blocks.end() && depth < max_depth) {
        for (int i = 0; i < ins->rows * ins->cols; ++i)
          count_layers(c, it->second.entities, layer, depth + 1, max_depth, out);
      }
      continue;
    }
    const char* type = std::visit(
        [](const auto& g) -> const char* {
          using G = std::decay_t<decltype(g)>;
          if constexpr (std::is_same_v<G, RawLine>)
            return "LINE";
          else if constexpr (std::is_same_v<G, RawPolyline>)
            return "POLYLINE";
          else if constexpr (std::is_same_v<G, RawArc>)
            return "ARC";
          else if constexpr (std::is_same_v<G, RawCircle>)
            return "CIRCLE";
          else if constexpr (std::is_same_v<G, RawText>)
            return g.multiline ? "MTEXT" : "TEXT";
          else if constexpr (std::is_same_v<G, RawHatch>)
            return "HATCH";
          else if constexpr (std::is_same_v<G, RawOther>)
            return g.type;
          else
            return "INSERT";
        },
        e.geometry);
    ++out[layer].by_type[type];
  }
}

// Maps block coordinates to the drawing: translate(p) * rotate * scale * translate(-base).
struct Transform {
  double a = 1, b = 0, c = 0, d = 1, tx = 0, ty = 0;  // x' = a x + b y + tx, y' = c x + d y + ty

  TPoint2D apply(const TPoint2D& p) const {
    return {a * p.x + b * p.y + tx, c * p.x + d * p.y + ty};
  }
  Transform then(const Transform& outer) const {
    return {outer.a * a + outer.b * c,
            outer.a * b + outer.b * d,
            outer.c * a + outer.d * c,
            outer.c * b + outer.d * d,
            outer.a * tx + outer.b * ty + outer.tx,
            outer.c * tx + outer.d * ty + outer.ty};
  }
  double det() const { return a * d - b * c; }
  // Uniform scale with optional mirror: circles stay circles.
  bool conformal() const {
    return std::abs(std::abs(a * a + c * c) - std::abs(b * b + d * d)) < 1e-9 * (a * a + c * c) &&
           std::abs(a * b + c * d) < 1e-9 * (a * a + c * c);
  }
  double scale() const { return std::sqrt(std::abs(det())); }
};

class Expander {
 public:
  Expander(const Collector& c, const DxfOptions& o, DxfDrawing& out, double unit)
      : c_(c), o_(o), out_(out) {
    root_.a = root_.d = unit;
  }

  void run() {
    for (const auto& e : c_.model)
      expand(e, root_, "", 0);
    for (const std::string& layer :
         adopt_wall_continuations(out_, unassigned_lines_, o_.max_wall_thickness))
      unassigned_.erase(layer);
    for (auto& [layer, n] : unassigned_) {
      out_.warnings.push_back("ignored " + std::to_string(n) + " entities on layer '" + layer +
                              "' (in no [dxf] *_layers list)");
    }
    if (missing_blocks_ > 0) {
      out_.warnings.push_back(std::to_string(missing_blocks_) +
                              " INSERTs name blocks the file does not define; skipped");
    }
  }

 private:
  void expand(const RawEntity& e, const Transform& t, const std::string& parent_layer, int depth) {
    const std::string& layer = effective_layer(e, parent_layer);
    if (const auto* ins = std::get_if<RawInsert>(&e.geometry)) {
      insert(*ins, e, layer, t, depth);
      return;
    }
    ++out_.entities_by_layer[layer];
    const Role role = role_of(layer, std::holds_alternative<RawText>(e.geometry), o_);
    if (role == Role::Ignore)
      return;
    if (role == Role::Unassigned) {
      ++unassigned_[layer];
      const auto* pl = std::get_if<RawPolyline>(&e.geometry);
      if (pl && pl->closed && pl->vertices.size() >= 3) {
        Path outline = polyline_path(*pl, t);
        outline.layer = layer;
        out_.unassigned_outlines.push_back(std::move(outline));
      } else if (pl && !pl->closed) {
        Path line = polyline_path(*pl, t);
        line.layer = layer;
        unassigned_lines_.push_back(std::move(line));
      } else if (const auto* l = std::get_if<RawLine>(&e.geometry)) {
        unassigned_lines_.push_back({{t.apply(l->a), t.apply(l->b)}, false, layer});
      }
      return;
    }
    std::visit([&](const auto& g) { emit(g, role, layer, t); }, e.geometry);
  }

  void insert(const RawInsert& ins, const RawEntity& e, const std::string& layer,
              const Transform& t, int depth) {
    const auto it = c_.blocks.find(ins.block);
    if (it == c_.blocks.end()) {
      ++missing_blocks_;
      return;
    }
    if (depth >= o_.max_block_depth) {
      throw InputError({.file = out_.file, .line = e.line, .entity = "INSERT '" + ins.block + "'"},
                       "blocks nest deeper than [dxf] max_block_depth = " +
                           std::to_string(o_.max_block_depth) + " (a block inserting itself?)");
    }
    const double ang = deg2rad(ins.angle_deg);
    const double ca = std::cos(ang), sa = std::sin(ang);
    const Block& block = it->second;
    for (int r = 0; r < ins.rows; ++r) {
      for (int col = 0; col < ins.cols; ++col) {
        // Array spacing runs along the insert's rotated axes.
        const double ox = col * ins.col_spacing, oy = r * ins.row_spacing;
        Transform local{ca * ins.sx,
                        -sa * ins.sy,
                        sa * ins.sx,
                        ca * ins.sy,
                        ins.p.x + ca * ox - sa * oy,
                        ins.p.y + sa * ox + ca * oy};
        Transform to_base{1, 0, 0, 1, -block.base.x, -block.base.y};
        const Transform full = to_base.then(local).then(t);
        for (const auto& child : block.entities)
          expand(child, full, layer, depth + 1);
      }
    }
  }

  std::size_t arc_steps(double r, double span_rad) const {
    const double tol = o_.arc_tolerance / out_.metres_per_unit;
    const double step = r > tol ? 2.0 * std::acos(1.0 - tol / r) : kPi / 2;
    return std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(std::abs(span_rad) / step)));
  }

  // Points of an arc from a0 to a1 (radians, counter-clockwise), endpoints included.
  std::vector<TPoint2D> arc_points(const TPoint2D& c, double r, double a0, double a1) const {
    while (a1 <= a0)
      a1 += 2 * kPi;
    const std::size_t n = arc_steps(r, a1 - a0);
    std::vector<TPoint2D> pts;
    for (std::size_t i = 0; i <= n; ++i) {
      const double a = a0 + (a1 - a0) * static_cast<double>(i) / static_cast<double>(n);
      pts.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return pts;
  }

  Path polyline_path(const RawPolyline& pl, const Transform& t) const {
    Path p{{}, pl.closed, {}};
    const std::size_t n = pl.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const RawVertex& v = pl.vertices[i];
      p.points.push_back(t.apply({v.x, v.y}));
      const bool has_next = i + 1 < n || pl.closed;
      if (!has_next || std::abs(v.bulge) < 1e-12)
        continue;
      const RawVertex& w = pl.vertices[(i + 1) % n];
      // bulge = tan(theta/4): the arc's included angle theta, its sign the turning direction.
      const double theta = 4.0 * std::atan(v.bulge);
      const double dx = w.x - v.x, dy = w.y - v.y, chord = std::hypot(dx, dy);
      if (chord < 1e-12)
        continue;
      const double r = chord / (2.0 * std::sin(std::abs(theta) / 2.0));
      const double h = r * std::cos(theta / 2.0);  // centre's offset from the chord midpoint
      const double s = theta > 0 ? 1.0 : -1.0;
      const TPoint2D c{(v.x + w.x) / 2 - s * h * dy / chord, (v.y + w.y) / 2 + s * h * dx / chord};
      const double a0 = std::atan2(v.y - c.y, v.x - c.x);
      const std::size_t steps = arc_steps(r, theta);
      for (std::size_t k = 1; k < steps; ++k) {
        const double a = a0 + theta * static_cast<double>(k) / static_cast<double>(steps);
        p.points.push_back(t.apply({c.x + r * std::cos(a), c.y + r * std::sin(a)}));
      }
    }
    if (p.closed && p.points.size() >= 2 && p.points.front() == p.points.back()) {
      p.points.pop_back();
    }
    return p;
  }

  void add_path(Role role, const std::string& layer, Path p) {
    if (p.points.size() < 2)
      return;
    p.layer = layer;
    switch (role) {
      case Role::Wall:
        out_.walls.push_back(std::move(p));
        break;
      case Role::Centerline:
        out_.centerline_walls.push_back(std::move(p));
        break;
      case Role::Obstacle:
        out_.obstacles.push_back(std::move(p));
        break;
      case Role::Region:
        out_.region_outlines.push_back(std::move(p));
        break;
      case Role::Door:
        out_.doors.push_back({{p.points.front(), p.points.back()}, false, false});
        break;
      default:
        break;
    }
  }

  void emit(const RawLine& l, Role role, const std::string& layer, const Transform& t) {
    add_path(role, layer, {{t.apply(l.a), t.apply(l.b)}, false, {}});
  }
  void emit(const RawPolyline& pl, Role role, const std::string& layer, const Transform& t) {
    add_path(role, layer, polyline_path(pl, t));
  }
  void emit(const RawCircle& c, Role role, const std::string& layer, const Transform& t) {
    auto pts = arc_points(c.c, c.r, 0.0, 2 * kPi);
    pts.pop_back();
    Path p{{}, true, {}};
    for (const auto& q : pts)
      p.points.push_back(t.apply(q));
    add_path(role == Role::Door ? Role::Obstacle : role, layer, std::move(p));
  }
  void emit(const RawArc& a, Role role, const std::string& layer, const Transform& t) {
    const double a0 = deg2rad(a.a0_deg);
    double a1 = deg2rad(a.a1_deg);
    while (a1 <= a0)
      a1 += 2 * kPi;
    const double span = a1 - a0;
    const double r_m = a.r * t.scale();
    const bool quarter = std::abs(span - kPi / 2) < deg2rad(15.0);
    const bool swing_layer = role == Role::Door || (role == Role::Wall && o_.arcs_are_doors);
    if (swing_layer && quarter && t.conformal())
      quarter_arc_radii_.push_back(r_m);
    const bool door_sized = r_m >= o_.door_min_width && r_m <= o_.door_max_width;
    const Swing swing{t.apply(a.c),
                      t.apply({a.c.x + a.r * std::cos(a0), a.c.y + a.r * std::sin(a0)}),
                      t.apply({a.c.x + a.r * std::cos(a1), a.c.y + a.r * std::sin(a1)}), r_m};
    if (swing_layer && quarter && door_sized && t.conformal()) {
      swings_.push_back(swing);
      return;
    }
    Path p{{}, false, {}};
    for (const auto& q : arc_points(a.c, a.r, a0, a1))
      p.points.push_back(t.apply(q));
    // A door drawn ajar (hal9k's swings open 16 degrees) is a swing only where its leaf is
    // drawn too; until that is known, its arc is a wall line like any other.
    const bool ajar = span >= deg2rad(3.0) && span <= kPi;
    if (role == Role::Wall && o_.arcs_are_doors && ajar && door_sized && t.conformal())
      ajar_swings_.push_back({swing, out_.walls.size()});
    add_path(role, layer, std::move(p));
  }
  void emit(const RawText& txt, Role role, const std::string& layer, const Transform& t) {
    if (role != Role::Label || txt.text.empty())
      return;
    const auto at = t.apply(txt.p);
    if (!std::isfinite(at.x) || !std::isfinite(at.y)) {
      throw InputError({.file = out_.file, .entity = "label '" + txt.text + "' on layer " + layer},
                       "is placed at a point that is not a finite number");
    }
    out_.labels.push_back({txt.text, at, layer});
  }
  void emit(const RawInsert&, Role, const std::string&, const Transform&) {}
  void emit(const RawOther&, Role, const std::string&, const Transform&) {}
  void emit(const RawHatch& h, Role, const std::string& layer, const Transform& t) {
    if (!o_.hatch_as_obstacles)
      return;
    for (const auto& loop : h.loops)
      add_path(Role::Obstacle, layer, polyline_path(loop, t));
  }

 public:
  struct Swing {
    TPoint2D hinge, end0, end1;
    double radius;
  };
  std::vector<Swing> swings_;
  // Arcs of door radius on wall layers that are not quarter circles, with the index of the
  // wall path drawn for each.
  struct AjarSwing {
    Swing arc;
    std::size_t wall;
  };
  std::vector<AjarSwing> ajar_swings_;
  // Radii of the quarter arcs where swings may be, door-sized or not, in the root transform's
  // units: the door widths a drawing without units offers to the guess of its unit.
  std::vector<double> quarter_arc_radii_;

 private:
  const Collector& c_;
  const DxfOptions& o_;
  DxfDrawing& out_;
  Transform root_;
  std::map<std::string, int> unassigned_;
  // Open lines on layers of no role, for adopt_wall_continuations.
  std::vector<Path> unassigned_lines_;
  int missing_blocks_ = 0;
};

double squared(double v) {
  return v * v;
}
double dist2(const TPoint2D& a, const TPoint2D& b) {
  return squared(a.x - b.x) + squared(a.y - b.y);
}

// A swing arc runs from the open leaf to the closed position on the far jamb. The leaf is the
// wall-layer line from the hinge to one arc end: that line is removed (an open door is not a
// wall) and the opening is the chord from the hinge to the other end.
void resolve_swings(const std::vector<Expander::Swing>& swings, DxfDrawing& d, double tol) {
  const double tol2 = tol * tol;
  for (const auto& s : swings) {
    const TPoint2D* closed_end = nullptr;
    for (int which = 0; which < 2 && !closed_end; ++which) {
      const TPoint2D& leaf_tip = which == 0 ? s.end0 : s.end1;
      auto it = std::find_if(d.walls.begin(), d.walls.end(), [&](const Path& p) {
        if (p.points.size() != 2 || p.closed)
          return false;
        const auto& a = p.points.front();
        const auto& b = p.points.back();
        return (dist2(a, s.hinge) <= tol2 && dist2(b, leaf_tip) <= tol2) ||
               (dist2(b, s.hinge) <= tol2 && dist2(a, leaf_tip) <= tol2);
      });
      if (it != d.walls.end()) {
        d.walls.erase(it);
        closed_end = which == 0 ? &s.end1 : &s.end0;
        continue;
      }
      // Drawn on a door layer, the leaf came out as a door line; it is no doorway either.
      auto leaf = std::find_if(d.doors.begin(), d.doors.end(), [&](const Door& door) {
        const auto& a = door.opening.point1;
        const auto& b = door.opening.point2;
        return !door.from_swing_arc && ((dist2(a, s.hinge) <= tol2 && dist2(b, leaf_tip) <= tol2) ||
                                        (dist2(b, s.hinge) <= tol2 && dist2(a, leaf_tip) <= tol2));
      });
      if (leaf != d.doors.end()) {
        d.doors.erase(leaf);
        closed_end = which == 0 ? &s.end1 : &s.end0;
      }
    }
    if (!closed_end) {
      // No leaf drawn: the closed position meets the far jamb, where a wall line ends; the open
      // end hangs in the room.
      auto nearest_wall_end = [&](const TPoint2D& q) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& p : d.walls) {
          best = std::min({best, dist2(p.points.front(), q), dist2(p.points.back(), q)});
        }
        return best;
      };
      closed_end = nearest_wall_end(s.end0) <= nearest_wall_end(s.end1) ? &s.end0 : &s.end1;
    }
    d.doors.push_back({{s.hinge, *closed_end}, true, false});
  }
}

// The wall-layer line from a swing's hinge out to the open end of its arc: the leaf of a door
// drawn ajar. Hand drawings leave it well off the arc (hal9k's leaves stop up to 11 cm from the
// arc's end on a 1 m door, a few degrees short of it), so it needs only to start within a tenth
// of the radius of the hinge, be as long as the radius to within 15 %, and point nearer the arc's
// end `tip` than its other end. Returns the line's index.
std::optional<std::size_t> leaf_of(const Expander::Swing& s, const TPoint2D& tip,
                                   const TPoint2D& other, const std::vector<Path>& walls,
                                   std::size_t arc, double tol) {
  const double near2 = squared(std::max(tol, 0.1 * s.radius));
  auto angle_to = [&](const TPoint2D& from, const TPoint2D& a, const TPoint2D& b) {
    return std::abs(std::remainder(
        std::atan2(b.y - from.y, b.x - from.x) - std::atan2(a.y - from.y, a.x - from.x), 2 * kPi));
  };
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Path& p = walls[i];
    if (i == arc || p.closed || p.points.size() != 2)
      continue;
    for (int end = 0; end < 2; ++end) {
      const TPoint2D& root = end == 0 ? p.points.front() : p.points.back();
      const TPoint2D& out = end == 0 ? p.points.back() : p.points.front();
      const double len = std::sqrt(dist2(root, out));
      if (dist2(root, s.hinge) > near2 || std::abs(len - s.radius) > 0.15 * s.radius)
        continue;
      if (angle_to(s.hinge, out, tip) < angle_to(s.hinge, out, other) &&
          angle_to(s.hinge, out, tip) < deg2rad(15.0))
        return i;
    }
  }
  return std::nullopt;
}

// Whether one straight piece of a wall path other than `arc` passes within `near` of both p and q.
bool on_one_wall_line(const TPoint2D& p, const TPoint2D& q, const std::vector<Path>& walls,
                      std::size_t arc, double near) {
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (i == arc)
      continue;
    for (const auto& s : walls[i].segments()) {
      if (s.length() > 2 * near && plane::distance_to_segment(p, s.point1, s.point2) <= near &&
          plane::distance_to_segment(q, s.point1, s.point2) <= near)
        return true;
    }
  }
  return false;
}

// A two-point wall line other than `arc` with an end within `near` of p.
std::optional<std::size_t> line_ending_at(const TPoint2D& p, const std::vector<Path>& walls,
                                          std::size_t arc, double near) {
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Path& w = walls[i];
    if (i != arc && !w.closed && w.points.size() == 2 &&
        (dist2(w.points.front(), p) <= near * near || dist2(w.points.back(), p) <= near * near))
      return i;
  }
  return std::nullopt;
}

// A door drawn ajar: an arc of door radius that is not a quarter circle, with its leaf drawn
// from the hinge to one end. The arc and the leaf are no walls; the doorway runs from the hinge
// to the arc's other end, the door's closed position.
void resolve_ajar_swings(const std::vector<Expander::AjarSwing>& ajar, DxfDrawing& d, double tol) {
  std::vector<bool> drop(d.walls.size(), false);
  for (const auto& [s, arc] : ajar) {
    bool found = false;
    for (int which = 0; which < 2 && !found; ++which) {
      const TPoint2D& tip = which == 0 ? s.end0 : s.end1;
      const TPoint2D& other = which == 0 ? s.end1 : s.end0;
      const auto leaf = leaf_of(s, tip, other, d.walls, arc, tol);
      if (!leaf || drop[*leaf])
        continue;
      drop[*leaf] = drop[arc] = true;
      d.doors.push_back({{s.hinge, other}, true, false});
      ++d.door_symbols.ajar_swings;
      found = true;
    }
    // No leaf from the hinge (hal9k's narrow door has its leaf drawn from 39 cm beside it): the
    // hinge and one end of the arc on one straight wall line still make a door closed along
    // that wall; a line ending at the arc's other end is then its leaf.
    for (int which = 0; which < 2 && !found; ++which) {
      const TPoint2D& closed = which == 0 ? s.end0 : s.end1;
      const TPoint2D& open = which == 0 ? s.end1 : s.end0;
      if (!on_one_wall_line(s.hinge, closed, d.walls, arc, std::max(tol, 0.1 * s.radius)))
        continue;
      drop[arc] = true;
      if (const auto leaf = line_ending_at(open, d.walls, arc, std::max(tol, 0.1 * s.radius)))
        drop[*leaf] = true;
      d.doors.push_back({{s.hinge, closed}, true, false});
      ++d.door_symbols.ajar_swings;
      found = true;
    }
  }
  std::size_t k = 0;
  d.walls.erase(
      std::remove_if(d.walls.begin(), d.walls.end(), [&](const Path&) { return drop[k++]; }),
      d.walls.end());
}

InputError no_wall_geometry(const DxfDrawing& d) {
  std::string layers;
  for (const auto& [name, n] : d.entities_by_layer) {
    layers += (layers.empty() ? "" : ", ") + name + " (" + std::to_string(n) + ")";
  }
  return InputError({.file = d.file},
                    "no usable wall geometry on layers matching [dxf] wall_layers or "
                    "centerline_layers; layers in the file: " +
                        (layers.empty() ? std::string("none") : layers));
}

// The drawing's size and door-like openings in its own units, from a first expansion at scale
// 1. It costs a second expansion, only for files that declare no units; arcs are then cut to
// arc_tolerance in drawing units, finer than needed in mm, which is cheap beside the polygons.
UnitsEvidence units_evidence(const Collector& c, const DxfOptions& o, const std::string& file) {
  DxfDrawing raw;
  raw.file = file;
  Expander expander(c, o, raw, 1.0);
  expander.run();
  if (raw.walls.empty() && raw.centerline_walls.empty())
    throw no_wall_geometry(raw);
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto* paths : {&raw.walls, &raw.centerline_walls}) {
    for (const Path& p : *paths) {
      for (const TPoint2D& q : p.points) {
        x0 = std::min(x0, q.x);
        x1 = std::max(x1, q.x);
        y0 = std::min(y0, q.y);
        y1 = std::max(y1, q.y);
      }
    }
  }
  UnitsEvidence e{.width = x1 - x0, .height = y1 - y0, .openings = expander.quarter_arc_radii_};
  for (const Door& door : raw.doors)
    e.openings.push_back(door.opening.length());
  return e;
}

// [dxf] units, else $INSUNITS, else [dxf] unitless_as, else a guess; the last two are warned.
DrawingUnit drawing_unit(const Collector& c, const DxfOptions& o, DxfDrawing& d) {
  if (o.units != DrawingUnit::Auto) {
    d.units_source = "[dxf] units";
    return o.units;
  }
  if (c.insunits && *c.insunits != 0) {
    d.units_source = "$INSUNITS " + std::to_string(*c.insunits);
    if (const auto unit = unit_for_insunits(*c.insunits)) {
      const auto overruled = overrule_header(*unit, units_evidence(c, o, d.file));
      if (!overruled)
        return *unit;
      d.warnings.push_back(overruled->reason + "; set [dxf] units if wrong");
      d.units_source =
          "$INSUNITS " + std::to_string(*c.insunits) + " overruled: " + overruled->reason;
      return overruled->unit;
    }
    throw InputError({.file = d.file, .entity = "$INSUNITS"},
                     "unsupported drawing units code " + std::to_string(*c.insunits) +
                         " (supported: 1 inch, 2 foot, 4 mm, 5 cm, 6 m, 14 dm); set [dxf] units");
  }
  if (o.unitless_as != DrawingUnit::Auto) {
    d.warnings.push_back("the drawing declares no units ($INSUNITS); read as " +
                         name_of(o.unitless_as) + " ([dxf] unitless_as)");
    d.units_source = "no $INSUNITS; [dxf] unitless_as";
    return o.unitless_as;
  }
  const UnitsEvidence evidence = units_evidence(c, o, d.file);
  const auto guess = guess_units(evidence);
  if (!guess) {
    std::ostringstream extent;
    extent << evidence.width << " x " << evidence.height;
    throw InputError({.file = d.file, .entity = "$INSUNITS"},
                     "the drawing declares no units, and its walls span " + extent.str() +
                         " units: no building 3-300 m across in mm, cm, m, inch or foot; set "
                         "[dxf] units");
  }
  d.warnings.push_back("no $INSUNITS; " + guess->reason + "; set [dxf] units if wrong");
  d.units_source = "guessed: " + guess->reason;
  return guess->unit;
}

}  // namespace

DxfDrawing read_dxf(const std::filesystem::path& path, const DxfOptions& options, bool one_view) {
  const std::string file = path.string();
  check_framing(path);

  Collector collector;
  DL_Dxf dxf;
  try {
    if (!dxf.in(file, &collector))
      throw InputError({.file = file}, "file cannot be read");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError({.file = file, .line = static_cast<int>(collector.pairs * 2)},
                     std::string("malformed DXF: ") + e.what());
  }
  collector.finish();

  DxfDrawing d;
  d.file = file;
  d.entities_read = collector.counts;
  std::map<std::string, LayerContent> layers;
  count_layers(collector, collector.model, "", 0, options.max_block_depth, layers);
  d.layer_roles = infer_layer_roles(layers, options);
  const DxfOptions effective = with_inferred_roles(options, d.layer_roles);
  d.units = drawing_unit(collector, effective, d);
  d.metres_per_unit = metres_per(d.units);

  Expander expander(collector, effective, d, d.metres_per_unit);
  expander.run();
  drop_axis_grids(d);
  const double tol = std::max(options.snap_tolerance, 1e-6);
  resolve_ajar_swings(expander.ajar_swings_, d, tol);
  resolve_swings(expander.swings_, d, tol);
  open_walls_at_doors(d, effective);
  adopt_building_outline(d, options.max_wall_thickness);
  if (one_view)
    choose_view(d, options);

  if (d.walls.empty() && d.centerline_walls.empty())
    throw no_wall_geometry(d);
  return d;
}

}  // namespace hycar::maps
