#pragma once

// What dxflib reports of a DXF file, kept raw (drawing units, object coordinates) until the
// blocks the entities may belong to are known: read_dxf's first pass. Private to the map
// reader, which is the only user of dxflib.

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <mrpt/math/TPoint2D.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "dxf_spline.h"
#include "hycar/maps/drawing_text.h"
#include "hycar/maps/layer_roles.h"

namespace hycar::maps::dxf {

using mrpt::math::TPoint2D;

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
// A SPLINE as drawn: its control points, knots and fit points arrive one by one after it.
struct RawSpline {
  SplineCurve curve;
};
struct RawHatch {
  std::vector<RawPolyline> loops;
};
// Entities never converted (points, faces, solids, dimensions), kept to tell what a layer holds.
struct RawOther {
  const char* type;
};
using RawGeometry = std::variant<RawLine, RawPolyline, RawArc, RawCircle, RawText, RawInsert,
                                 RawHatch, RawSpline, RawOther>;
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
inline std::string plain_mtext(const std::string& s) {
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

  void addSpline(const DL_SplineData& d) override {
    add("SPLINE",
        RawSpline{SplineCurve{.degree = static_cast<int>(d.degree), .closed = (d.flags & 1) != 0}});
    spline_ = &std::get<RawSpline>(target().back().geometry).curve;
  }
  void addControlPoint(const DL_ControlPointData& d) override {
    if (!spline_)
      return;
    spline_->control.push_back(xy(d.x, d.y));
    spline_->weights.push_back(d.w);
  }
  void addKnot(const DL_KnotData& d) override {
    if (spline_)
      spline_->knots.push_back(d.k);
  }
  void addFitPoint(const DL_FitPointData& d) override {
    if (spline_)
      spline_->fit.push_back(xy(d.x, d.y));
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
    spline_ = nullptr;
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
  SplineCurve* spline_ = nullptr;  // the SPLINE its points and knots still arrive for
  std::string mtext_chunks_;
  std::optional<DrawingText> text_;
  std::unordered_map<std::string, std::string> printable_;
};

// The layer an entity counts on: entities drawn on layer 0 inside a block take the layer of
// the INSERT that places them.
inline const std::string& effective_layer(const RawEntity& e, const std::string& parent_layer) {
  return (e.layer == "0" && !parent_layer.empty()) ? parent_layer : e.layer;
}

// What each layer holds, blocks expanded as the Expander will expand them; a block nesting
// deeper than max_block_depth is left to the Expander to refuse.
void count_layers(const Collector& c, const std::vector<RawEntity>& entities,
                  const std::string& parent_layer, int depth, int max_depth,
                  std::map<std::string, LayerContent>& out);

}  // namespace hycar::maps::dxf
