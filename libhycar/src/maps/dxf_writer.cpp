#include "hycar/maps/dxf_writer.h"

#include <dl_attributes.h>
#include <dl_codes.h>
#include <dl_dxf.h>
#include <dl_entities.h>
#include <dl_writer_ascii.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"

namespace hycar::maps {
namespace fs = std::filesystem;
namespace {

constexpr int kDefaultLayerColor = 7;
constexpr int kByLayer = 256;
// dxflib's DIMSTYLE table entry (required in R2000 even without dimensions) is sized for this.
constexpr double kDimStyleTextHeight = 2.5;

// DXF symbol names (layers, styles, blocks) compare case-insensitively.
std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

bool same_name(const std::string& a, const std::string& b) {
  return upper(a) == upper(b);
}

void require(bool ok, const std::string& what) {
  if (!ok)
    throw std::logic_error("DxfWriter: " + what);
}

DL_Attributes by_layer(const std::string& layer) {
  return DL_Attributes(layer, kByLayer, -1, "BYLAYER", 1.0);
}

DL_StyleData text_style(const std::string& name) {
  return DL_StyleData(name, 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", "");
}

}  // namespace

// dxflib picks an entity's flavour from the version its DL_Dxf was opened with, so old-style
// polylines go through a second DL_Dxf set to R12 while everything else is R2000.
struct DxfWriter::EntityWriter {
  DL_Dxf& dxf;
  DL_Dxf& r12;
  DL_WriterA& dw;

  void operator()(const Line& e) const {
    dxf.writeLine(dw, DL_LineData(e.x0, e.y0, 0.0, e.x1, e.y1, 0.0), by_layer(e.layer));
  }

  void operator()(const Polyline& e) const {
    DL_Dxf& flavour = e.old_style ? r12 : dxf;
    flavour.writePolyline(dw,
                          DL_PolylineData(static_cast<int>(e.pts.size()), 0, 0, e.closed ? 1 : 0),
                          by_layer(e.layer));
    for (const Vertex& v : e.pts)
      flavour.writeVertex(dw, DL_VertexData(v.x, v.y, 0.0, v.bulge));
    flavour.writePolylineEnd(dw);
  }

  void operator()(const Arc& e) const {
    dxf.writeArc(dw, DL_ArcData(e.cx, e.cy, 0.0, e.r, e.start_deg, e.end_deg), by_layer(e.layer));
  }

  void operator()(const Circle& e) const {
    dxf.writeCircle(dw, DL_CircleData(e.cx, e.cy, 0.0, e.r), by_layer(e.layer));
  }

  void operator()(const Text& e) const {
    if (e.multiline) {
      constexpr int kTopLeft = 1, kLeftToRight = 1, kAtLeast = 1;
      constexpr double kNoWrap = 0.0;
      dxf.writeMText(dw,
                     DL_MTextData(e.x, e.y, 0.0, 1.0, 0.0, 0.0, e.height, kNoWrap, kTopLeft,
                                  kLeftToRight, kAtLeast, 1.0, e.text, e.style, 0.0),
                     by_layer(e.layer));
    } else {
      dxf.writeText(
          dw,
          DL_TextData(e.x, e.y, 0.0, e.x, e.y, 0.0, e.height, 1.0, 0, 0, 0, e.text, e.style, 0.0),
          by_layer(e.layer));
    }
  }

  void operator()(const Insert& e) const {
    dxf.writeInsert(
        dw, DL_InsertData(e.block, e.x, e.y, 0.0, e.sx, e.sy, 1.0, e.rot_deg, 1, 1, 0.0, 0.0),
        by_layer(e.layer));
  }

  void operator()(const Hatch& e) const {
    const DL_HatchData hatch(1, true, 1.0, 0.0, "SOLID");
    const DL_HatchLoopData loop(4);
    dxf.writeHatch1(dw, hatch, by_layer(e.layer));
    dxf.writeHatchLoop1(dw, loop);
    const double xs[] = {e.x0, e.x1, e.x1, e.x0};
    const double ys[] = {e.y0, e.y0, e.y1, e.y1};
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      dxf.writeHatchEdge(dw, DL_HatchEdgeData(xs[i], ys[i], xs[j], ys[j]));
    }
    dxf.writeHatchLoop2(dw, loop);
    dxf.writeHatch2(dw, hatch, by_layer(e.layer));
  }

  void operator()(const Point& e) const {
    dxf.writePoint(dw, DL_PointData(e.x, e.y, 0.0), by_layer(e.layer));
  }

  void operator()(const FilledRect& e) const {
    if (e.fill == Fill::Solid) {
      // SOLID corners run in a Z: the third and fourth are swapped against the outline.
      dxf.writeSolid(dw, DL_SolidData(e.x0, e.y0, 0, e.x1, e.y0, 0, e.x0, e.y1, 0, e.x1, e.y1, 0),
                     by_layer(e.layer));
    } else {
      dxf.write3dFace(dw, DL_3dFaceData(e.x0, e.y0, 0, e.x1, e.y0, 0, e.x1, e.y1, 0, e.x0, e.y1, 0),
                      by_layer(e.layer));
    }
  }
};

DxfWriter::DxfWriter(int insunits, Version version, std::string codepage)
    : insunits_(insunits), version_(version), codepage_(std::move(codepage)) {}

void DxfWriter::add_layer(const std::string& name, int color) {
  require(!name.empty(), "layer name must not be empty");
  require(color >= 1 && color <= 255, "layer color must be an ACI index 1..255");
  for (Layer& layer : layers_) {
    if (same_name(layer.name, name)) {
      layer.color = color;
      return;
    }
  }
  layers_.push_back({name, color});
}

void DxfWriter::add_text_style(const std::string& name) {
  require(!name.empty(), "text style name must not be empty");
  if (same_name(name, "Standard"))
    return;
  for (const std::string& style : styles_) {
    if (same_name(style, name))
      return;
  }
  styles_.push_back(name);
}

void DxfWriter::line(const std::string& layer, double x0, double y0, double x1, double y1) {
  add(Line{layer, x0, y0, x1, y1});
}

void DxfWriter::polyline(const std::string& layer, std::vector<Vertex> pts, bool closed) {
  require(pts.size() >= 2, "a polyline needs at least two vertices");
  add(Polyline{layer, std::move(pts), closed, false});
}

void DxfWriter::polyline2d(const std::string& layer, std::vector<Vertex> pts, bool closed) {
  require(pts.size() >= 2, "a polyline needs at least two vertices");
  add(Polyline{layer, std::move(pts), closed, true});
}

void DxfWriter::arc(const std::string& layer, double cx, double cy, double r, double start_deg,
                    double end_deg) {
  require(r > 0, "arc radius must be positive");
  add(Arc{layer, cx, cy, r, start_deg, end_deg});
}

void DxfWriter::circle(const std::string& layer, double cx, double cy, double r) {
  require(r > 0, "circle radius must be positive");
  add(Circle{layer, cx, cy, r});
}

void DxfWriter::text(const std::string& layer, double x, double y, double height,
                     const std::string& text, const std::string& style) {
  require(height > 0, "text height must be positive");
  add(Text{layer, x, y, height, text, style, false});
}

void DxfWriter::mtext(const std::string& layer, double x, double y, double height,
                      const std::string& text) {
  require(height > 0, "text height must be positive");
  add(Text{layer, x, y, height, text, "Standard", true});
}

void DxfWriter::insert(const std::string& layer, const std::string& block, double x, double y,
                       double sx, double sy, double rot_deg) {
  require(!block.empty(), "insert needs a block name");
  add(Insert{layer, block, x, y, sx, sy, rot_deg});
}

void DxfWriter::hatch_rectangle(const std::string& layer, double x0, double y0, double x1,
                                double y1) {
  require(x0 != x1 && y0 != y1, "a hatch rectangle must have an area");
  add(Hatch{layer, x0, y0, x1, y1});
}

void DxfWriter::point(const std::string& layer, double x, double y) {
  add(Point{layer, x, y});
}

void DxfWriter::fill_rectangle(const std::string& layer, Fill fill, double x0, double y0, double x1,
                               double y1) {
  require(x0 != x1 && y0 != y1, "a filled rectangle must have an area");
  add(FilledRect{layer, fill, x0, y0, x1, y1});
}

void DxfWriter::check_version(const Entity& e) const {
  if (version_ != Version::R12)
    return;
  const auto* text = std::get_if<Text>(&e);
  require(!(text && text->multiline), "R12 has no MTEXT");
  require(!std::holds_alternative<Hatch>(e), "R12 has no HATCH");
}

void DxfWriter::begin_block(const std::string& name, double base_x, double base_y) {
  require(!open_block_, "block '" + name + "' begun inside block '" +
                            (open_block_ ? blocks_[*open_block_].name : "") + "'");
  require(!name.empty() && name.front() != '*', "block names must be non-empty, without '*'");
  for (const Block& block : blocks_) {
    require(!same_name(block.name, name), "block '" + name + "' defined twice");
  }
  blocks_.push_back({name, base_x, base_y, {}});
  open_block_ = blocks_.size() - 1;
}

void DxfWriter::end_block() {
  require(open_block_.has_value(), "end_block without begin_block");
  open_block_.reset();
}

void DxfWriter::add(Entity entity) {
  const std::string& layer =
      std::visit([](const auto& e) -> const std::string& { return e.layer; }, entity);
  require(!layer.empty(), "entity layer must not be empty");
  check_version(entity);
  const bool known = std::any_of(used_layers_.begin(), used_layers_.end(),
                                 [&](const std::string& used) { return same_name(used, layer); });
  if (!known)
    used_layers_.push_back(layer);
  (open_block_ ? blocks_[*open_block_].entities : entities_).push_back(std::move(entity));
}

std::vector<DxfWriter::Layer> DxfWriter::all_layers() const {
  // Layer 0 must exist in every drawing; it comes first as CAD programs write it.
  std::vector<Layer> layers{{"0", kDefaultLayerColor}};
  const auto find = [&](const std::string& name) {
    return std::find_if(layers.begin(), layers.end(),
                        [&](const Layer& layer) { return same_name(layer.name, name); });
  };
  for (const Layer& layer : layers_) {
    if (auto it = find(layer.name); it != layers.end()) {
      it->color = layer.color;
    } else {
      layers.push_back(layer);
    }
  }
  for (const std::string& name : used_layers_) {
    if (find(name) == layers.end())
      layers.push_back({name, kDefaultLayerColor});
  }
  return layers;
}

std::vector<const DxfWriter::Block*> DxfWriter::blocks_in_dependency_order() const {
  // Inner blocks are written before the blocks that insert them, so that single-pass readers
  // know every block by the time it is referenced.
  const auto index_of = [&](const std::string& name) {
    for (std::size_t i = 0; i < blocks_.size(); ++i) {
      if (same_name(blocks_[i].name, name))
        return i;
    }
    throw std::logic_error("DxfWriter: insert of undefined block '" + name + "'");
  };
  enum class State { kUnvisited, kVisiting, kDone };
  std::vector<State> state(blocks_.size(), State::kUnvisited);
  std::vector<const Block*> order;
  const auto visit = [&](const auto& self, std::size_t i) -> void {
    if (state[i] == State::kDone)
      return;
    require(state[i] != State::kVisiting,
            "block '" + blocks_[i].name + "' inserts itself, directly or through other blocks");
    state[i] = State::kVisiting;
    for (const Entity& e : blocks_[i].entities) {
      if (const auto* ins = std::get_if<Insert>(&e))
        self(self, index_of(ins->block));
    }
    state[i] = State::kDone;
    order.push_back(&blocks_[i]);
  };
  for (std::size_t i = 0; i < blocks_.size(); ++i)
    visit(visit, i);
  for (const Entity& e : entities_) {
    if (const auto* ins = std::get_if<Insert>(&e))
      index_of(ins->block);
  }
  return order;
}

void DxfWriter::save(const fs::path& path) const {
  require(!open_block_,
          "block '" + (open_block_ ? blocks_[*open_block_].name : "") + "' still open at save");
  const std::vector<const Block*> blocks = blocks_in_dependency_order();
  const std::vector<Layer> layers = all_layers();

  write_atomically_via_path(path, [&](const fs::path& tmp) {
    const bool r12_file = version_ == Version::R12;
    DL_Dxf dxf;
    DL_Dxf r12;
    // DL_Dxf learns its version only from out(); this opens and drops a writer on the same
    // temporary, which the real writer below truncates again.
    delete r12.out(tmp.c_str(), DL_Codes::AC1009);
    std::unique_ptr<DL_WriterA> dw(
        dxf.out(tmp.c_str(), r12_file ? DL_Codes::AC1009 : DL_Codes::AC1015));
    if (!dw) {
      throw InputError({.file = path.string()}, "cannot write output: cannot create " +
                                                    tmp.filename().string() + " beside it");
    }
    const EntityWriter writer{dxf, r12, *dw};

    dxf.writeHeader(*dw);
    if (insunits_ >= 0) {
      dw->dxfString(9, "$INSUNITS");
      dw->dxfInt(70, insunits_);
    }
    if (!codepage_.empty()) {
      dw->dxfString(9, "$DWGCODEPAGE");
      dw->dxfString(3, codepage_);
    }
    dw->sectionEnd();

    dw->sectionTables();
    dxf.writeVPort(*dw);
    dw->tableLinetypes(3);
    dxf.writeLinetype(*dw, DL_LinetypeData("BYBLOCK", "", 0, 0, 0.0));
    dxf.writeLinetype(*dw, DL_LinetypeData("BYLAYER", "", 0, 0, 0.0));
    dxf.writeLinetype(*dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
    dw->tableEnd();
    dw->tableLayers(static_cast<int>(layers.size()));
    for (const Layer& layer : layers) {
      dxf.writeLayer(*dw, DL_LayerData(layer.name, 0),
                     DL_Attributes("", layer.color, -1, "CONTINUOUS", 1.0));
    }
    dw->tableEnd();
    // "Standard" must be written first: the DIMSTYLE below refers to its handle.
    dw->tableStyle(static_cast<int>(styles_.size()) + 1);
    dxf.writeStyle(*dw, text_style("Standard"));
    for (const std::string& style : styles_)
      dxf.writeStyle(*dw, text_style(style));
    dw->tableEnd();
    dxf.writeView(*dw);
    dxf.writeUcs(*dw);
    dw->tableAppid(1);
    dxf.writeAppid(*dw, "ACAD");
    dw->tableEnd();
    if (!r12_file) {
      dxf.writeDimStyle(*dw, kDimStyleTextHeight, 0.625, 0.625, 0.625, kDimStyleTextHeight);
      dxf.writeBlockRecord(*dw);
      for (const Block* block : blocks)
        dxf.writeBlockRecord(*dw, block->name);
      dw->tableEnd();
    }
    dw->sectionEnd();

    dw->sectionBlocks();
    for (const char* space : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
      if (r12_file)
        continue;  // layout blocks came with AutoCAD R13
      dxf.writeBlock(*dw, DL_BlockData(space, 0, 0.0, 0.0, 0.0));
      dxf.writeEndBlock(*dw, space);
    }
    for (const Block* block : blocks) {
      dxf.writeBlock(*dw, DL_BlockData(block->name, 0, block->base_x, block->base_y, 0.0));
      for (const Entity& e : block->entities)
        std::visit(writer, e);
      dxf.writeEndBlock(*dw, block->name);
    }
    dw->sectionEnd();

    dw->sectionEntities();
    for (const Entity& e : entities_)
      std::visit(writer, e);
    dw->sectionEnd();

    if (!r12_file) {
      dxf.writeObjects(*dw);
      dxf.writeObjectsEnd(*dw);
    }
    dw->dxfEOF();
    dw->close();

    // DL_WriterA keeps its stream to itself: only a file that could not be written at all (and
    // stayed empty) can be caught here.
    std::error_code ec;
    if (fs::file_size(tmp, ec) == 0 || ec) {
      throw InputError({.file = path.string()}, "cannot write output: write failed (disk full?)");
    }
  });
}

}  // namespace hycar::maps
