#include <mrpt/core/bits_math.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <variant>

#include "door_swings.h"
#include "dxf_collector.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/axis_grids.h"
#include "hycar/maps/building_outline.h"
#include "hycar/maps/door_symbols.h"
#include "hycar/maps/drawing_views.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_framing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/layer_roles.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/units_guess.h"
#include "hycar/maps/wall_continuations.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using namespace dxf;

constexpr double kPi = 3.14159265358979323846;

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
    if (unreadable_splines_ > 0) {
      out_.warnings.push_back(std::to_string(unreadable_splines_) +
                              " SPLINEs have neither a consistent knot vector nor fit points; "
                              "skipped");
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
      } else if (const auto* sp = std::get_if<RawSpline>(&e.geometry)) {
        Path curve = spline_path(*sp, t);
        curve.layer = layer;
        if (curve.closed && curve.points.size() >= 3)
          out_.unassigned_outlines.push_back(std::move(curve));
        else if (!curve.closed && curve.points.size() >= 2)
          unassigned_lines_.push_back(std::move(curve));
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
    const double ang = mrpt::DEG2RAD(ins.angle_deg);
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

  // The curve in the drawing, in chords within [dxf] arc_tolerance of it. An affine map takes a
  // NURBS curve to the one of the mapped control points, so the block's transform is applied
  // to them, not to the chords.
  Path spline_path(const RawSpline& sp, const Transform& t) {
    SplineCurve curve = sp.curve;
    for (auto& q : curve.control)
      q = t.apply(q);
    for (auto& q : curve.fit)
      q = t.apply(q);
    auto points = spline_points(curve, o_.arc_tolerance);
    if (!points) {
      ++unreadable_splines_;
      return {};
    }
    Path p{std::move(*points), curve.closed, {}};
    // A curve that ends where it starts is closed, whatever its flag, and lists that point once.
    if (p.points.size() >= 2 && p.points.front() == p.points.back()) {
      p.closed = true;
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
    const double a0 = mrpt::DEG2RAD(a.a0_deg);
    double a1 = mrpt::DEG2RAD(a.a1_deg);
    while (a1 <= a0)
      a1 += 2 * kPi;
    const double span = a1 - a0;
    const double r_m = a.r * t.scale();
    const bool quarter = std::abs(span - kPi / 2) < mrpt::DEG2RAD(15.0);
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
    const bool ajar = span >= mrpt::DEG2RAD(3.0) && span <= kPi;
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
  // On a door layer a curve is a swing, often drawn as a few spline pieces, or part of the
  // symbol: never the straight leaf or threshold a door line is, so it is left out there.
  void emit(const RawSpline& sp, Role role, const std::string& layer, const Transform& t) {
    if (role != Role::Door)
      add_path(role, layer, spline_path(sp, t));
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
  using Swing = DoorSwing;
  std::vector<Swing> swings_;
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
  int unreadable_splines_ = 0;
};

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
  check_dxf_framing(path);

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
