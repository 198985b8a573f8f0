#include <CGAL/Arr_default_overlay_traits.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_overlay_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arr_walk_along_line_point_location.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/exact_junctions.h"
#include "hycar/maps/open_sides.h"
#include "hycar/maps/polygon_map.h"
#include "hycar/maps/room_outlines.h"
#include "hycar/maps/wall_bodies.h"
#include "hycar/maps/wall_gaps.h"
#include "hycar/maps/wall_joins.h"
#include "hycar/maps/wall_snapping.h"
#include "hycar/maps/wall_style.h"
#include "sealed_pockets.h"

namespace hycar::maps {
namespace {

using Kernel = CGAL::Epeck;
using Traits = CGAL::Arr_segment_traits_2<Kernel>;
using KPoint = Kernel::Point_2;
using KSegment = Traits::Curve_2;
using Arrangement = CGAL::Arrangement_2<Traits, CGAL::Arr_face_extended_dcel<Traits, int>>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using KPolygon = CGAL::Polygon_2<Kernel>;
using mrpt::math::TPoint2D;

constexpr int kSolid = 0;
constexpr int kFree = 1;

void add_path_segments(const Path& p, std::vector<KSegment>& out) {
  for (const auto& s : p.segments())
    out.emplace_back(KPoint(s.point1.x, s.point1.y), KPoint(s.point2.x, s.point2.y));
}

// A centre-line wall is the rectangle around each of its segments, half the thickness to each
// side and at each end, so that walls meeting at corners leave no notch.
void add_wall_body(const Path& p, double thickness, std::vector<KPolygon>& out) {
  const double h = thickness / 2;
  const std::size_t n = p.points.size();
  const std::size_t edges = p.closed ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    const TPoint2D& a = p.points[i];
    const TPoint2D& b = p.points[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= 0)
      continue;
    const double ux = (b.x - a.x) / len * h, uy = (b.y - a.y) / len * h;
    const KPoint c[4] = {{a.x - ux + uy, a.y - uy - ux},
                         {b.x + ux + uy, b.y + uy - ux},
                         {b.x + ux - uy, b.y + uy + ux},
                         {a.x - ux - uy, a.y - uy + ux}};
    KPolygon rect(c, c + 4);
    if (rect.is_clockwise_oriented())
      rect.reverse_orientation();
    out.push_back(std::move(rect));
  }
}

double to_d(const Kernel::FT& v) {
  return CGAL::to_double(v);
}

// Net area over boundary length, doubled: about the width of a long strip, so it tells a wall
// body (two faces a few centimetres apart) from a room.
struct FaceMeasure {
  double area = 0, perimeter = 0;
  double width() const { return perimeter > 0 ? 2 * area / perimeter : 0.0; }
};

// A face's area, and the perimeter its width is judged by. The outline counts, and so does a
// hole at least as large as the face: the inside of a ring of wall. A smaller hole is a thing
// standing in the face (a column, a basin, a WC pan drawn on the structure layer), and does
// not make a room narrower than a wall.
FaceMeasure measure(Arrangement::Face_const_handle f) {
  auto walk = [&](Arrangement::Ccb_halfedge_const_circulator first) {
    double area2 = 0, perimeter = 0;
    auto he = first;
    do {
      const auto& s = he->source()->point();
      const auto& t = he->target()->point();
      const double sx = to_d(s.x()), sy = to_d(s.y()), tx = to_d(t.x()), ty = to_d(t.y());
      area2 += sx * ty - tx * sy;
      if (he->twin()->face() != f)
        perimeter += std::hypot(tx - sx, ty - sy);
    } while (++he != first);
    return FaceMeasure{.area = std::abs(area2) / 2, .perimeter = perimeter};
  };
  const FaceMeasure outer = walk(f->outer_ccb());
  std::vector<FaceMeasure> holes;
  double area = outer.area;
  for (auto inner = f->inner_ccbs_begin(); inner != f->inner_ccbs_end(); ++inner) {
    holes.push_back(walk(*inner));
    area -= holes.back().area;
  }
  double perimeter = outer.perimeter;
  for (const FaceMeasure& h : holes) {
    if (h.area >= area)
      perimeter += h.perimeter;
  }
  return {.area = area, .perimeter = perimeter};
}

// Merges neighbouring faces of the same kind so that what remains are the maximal free and
// solid areas, whose boundaries are exactly the free-space boundary.
void dissolve_inner_edges(Arrangement& arr) {
  std::vector<Arrangement::Halfedge_handle> inner;
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    if (e->face()->data() == e->twin()->face()->data())
      inner.push_back(e);
  }
  for (auto e : inner)
    arr.remove_edge(e);
}

// A ring without the vertices that lie on the straight line between their neighbours.
mrpt::math::TPolygon2D ring_of(Arrangement::Ccb_halfedge_const_circulator first) {
  std::vector<KPoint> pts;
  auto he = first;
  do {
    pts.push_back(he->source()->point());
  } while (++he != first);
  mrpt::math::TPolygon2D ring;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const KPoint& prev = pts[(i + n - 1) % n];
    const KPoint& next = pts[(i + 1) % n];
    if (n > 3 && CGAL::collinear(prev, pts[i], next))
      continue;
    ring.emplace_back(to_d(pts[i].x()), to_d(pts[i].y()));
  }
  return ring;
}

KPolygon polygon_of(Arrangement::Ccb_halfedge_const_circulator first) {
  KPolygon poly;
  auto he = first;
  do {
    poly.push_back(he->source()->point());
  } while (++he != first);
  return poly;
}

// Free where the rooms arrangement says free and no solid (obstacle, wall body) covers it.
struct FreeOverlay
    : CGAL::_Arr_default_overlay_traits_base<Arrangement, PolygonSet::Arrangement_2, Arrangement> {
  void create_face(Face_handle_A rooms, Face_handle_B solid, Face_handle_R result) const override {
    result->set_data(rooms->data() == kFree && !solid->contained() ? kFree : kSolid);
  }
};

// The drawing's walls split by style: faces of double-line layers, and centre-lines (those of
// centerline_layers and of single-line wall layers).
// Piers are faces whatever their layer's style: their outline is the wall's surface.
struct WallLines {
  std::vector<Path> faces;
  std::vector<bool> piers;  // by face
  std::vector<Path> centre_lines;
};

WallLines wall_lines(const DxfDrawing& drawing, const std::vector<LayerWallStyle>& styles,
                     const DxfOptions& options) {
  WallLines w;
  w.centre_lines = drawing.centerline_walls;
  const std::vector<bool> piers = wall_bodies(
      drawing.walls, drawing.labels, options.max_pier_thickness, options.max_wall_thickness);
  for (std::size_t i = 0; i < drawing.walls.size(); ++i) {
    const Path& p = drawing.walls[i];
    const auto style = std::find_if(styles.begin(), styles.end(),
                                    [&](const LayerWallStyle& s) { return s.layer == p.layer; });
    const bool single = style != styles.end() && style->style == WallStyle::Single;
    if (single && !piers[i]) {
      w.centre_lines.push_back(p);
    } else {
      w.faces.push_back(p);
      w.piers.push_back(piers[i]);
    }
  }
  return w;
}

// The snapped wall lines (faces first, then centre-lines), and the gaps between their ends.
struct SnappedWalls {
  std::vector<Path> lines;
  std::size_t first_centre = 0;
  std::vector<WallGap> gaps;
  std::vector<mrpt::math::TSegment2D> loose_caps;
};

SnappedWalls snapped_walls(const WallLines& w, const DxfDrawing& drawing,
                           const DxfOptions& options) {
  SnappedWalls s;
  s.lines = w.faces;
  s.first_centre = w.faces.size();
  s.lines.insert(s.lines.end(), w.centre_lines.begin(), w.centre_lines.end());
  snap_and_extend(s.lines, options.snap_tolerance);
  snap_outline_vertices(s.lines, options.snap_tolerance);
  join_centre_line_ends(s.lines, s.first_centre, options);
  const auto split = s.lines.begin() + static_cast<long>(s.first_centre);
  WallOpenings openings = find_wall_gaps({s.lines.begin(), split}, {split, s.lines.end()},
                                         drawing.doors, options, w.piers);
  s.gaps = std::move(openings.gaps);
  s.loose_caps = std::move(openings.loose_caps);
  return s;
}

void add_segment(const mrpt::math::TSegment2D& s, std::vector<KSegment>& out) {
  out.emplace_back(KPoint(s.point1.x, s.point1.y), KPoint(s.point2.x, s.point2.y));
}

// An end of the line across a gap, the middle of a jamb, lies on the jamb in floating point
// but, where the jamb is slanted, a rounding off it in exact arithmetic: the crack left so let
// oliland's office floor out through its west front. Where it is off, it is tied to both ends
// of the jamb.
void tie_to_jambs(const WallGap& g, std::vector<KSegment>& out) {
  for (int i = 0; i < 2; ++i) {
    const auto& jamb = g.jambs[static_cast<std::size_t>(i)];
    if (!jamb)
      continue;
    const auto& m = i == 0 ? g.across.point1 : g.across.point2;
    const KPoint end(m.x, m.y);
    const KPoint a(jamb->point1.x, jamb->point1.y), b(jamb->point2.x, jamb->point2.y);
    if (CGAL::collinear(a, b, end))
      continue;
    out.emplace_back(end, a);
    out.emplace_back(end, b);
  }
}

// The line across the gap, and the drawn door across it: the free space then ends at that
// door, not at the closure behind it, and no sliver of threshold is left between the two.
void add_closure(const WallGap& g, std::vector<KSegment>& out) {
  add_segment(g.across, out);
  tie_to_jambs(g, out);
  if (g.drawn_door && g.drawn_door->point1 != g.drawn_door->point2)
    add_segment(*g.drawn_door, out);
}

bool in_unbounded_face(const Arrangement& arr, const mrpt::math::TPoint2D& p) {
  const CGAL::Arr_walk_along_line_point_location<Arrangement> locator(arr);
  const auto where = locator.locate(KPoint(p.x, p.y));
  if (const auto* f = boost::get<Arrangement::Face_const_handle>(&where))
    return (*f)->is_unbounded();
  if (const auto* e = boost::get<Arrangement::Halfedge_const_handle>(&where))
    return (*e)->face()->is_unbounded() || (*e)->twin()->face()->is_unbounded();
  return false;
}

// The outside lies on one side of the gap: in `closed`, where every gap is shut, a point `reach`
// either side of its middle (past the wall and the door drawn in it) is in the unbounded face.
// Asking with the gap's neighbours shut too keeps a doorway between two rooms from counting as
// exterior because a doorway elsewhere, spanned by a door drawn open, joins the whole building
// to the outside.
bool opens_to_outside(const Arrangement& closed, const WallGap& g, double reach) {
  const auto& o = g.across;
  const double dx = o.point2.x - o.point1.x, dy = o.point2.y - o.point1.y;
  const double len = std::hypot(dx, dy);
  if (len <= 0)
    return false;
  const double mx = (o.point1.x + o.point2.x) / 2, my = (o.point1.y + o.point2.y) / 2;
  const double nx = -dy / len * reach, ny = dx / len * reach;
  return in_unbounded_face(closed, {mx + nx, my + ny}) ||
         in_unbounded_face(closed, {mx - nx, my - ny});
}

// The wall segments of the rooms' arrangement, with the gaps closed, so that an open doorway
// does not join a room to the outside. Gaps a door of the drawing spans are closed only where
// they open onto the outside: closing every one moves vertices of the free space in plans that
// need none closed (office.dxf came out with two more regions), at the cost of a second
// arrangement, to ask, for plans with such gaps. A gap a door spans keeps its caps all the same:
// without them the body of a double-line wall whose faces stop open (a swing drawn on the wall
// layer, no jamb lines) joined the rooms either side round the door (gaps-with-arcs.dxf came out
// one room).
std::vector<KSegment> room_walls(const SnappedWalls& walls, const DxfOptions& options) {
  std::vector<KSegment> out;
  for (const auto& p : walls.lines)
    add_path_segments(p, out);
  for (const auto& c : walls.loose_caps)
    add_segment(c, out);
  std::vector<const WallGap*> spanned;
  for (const auto& g : walls.gaps) {
    for (const auto& c : g.caps)
      add_segment(c, out);
    if (g.drawn_door)
      spanned.push_back(&g);
    else
      add_closure(g, out);
  }
  if (spanned.empty())
    return out;
  std::vector<KSegment> all = out;
  for (const WallGap* g : spanned)
    add_closure(*g, all);
  Arrangement closed;
  CGAL::insert(closed, all.begin(), all.end());
  const double reach = std::max(options.max_wall_thickness, options.wall_thickness);
  for (const WallGap* g : spanned) {
    if (opens_to_outside(closed, *g, reach))
      add_closure(*g, out);
  }
  return out;
}

mrpt::math::TSegment2D to_segment(const KSegment& s) {
  return {{CGAL::to_double(s.source().x()), CGAL::to_double(s.source().y())},
          {CGAL::to_double(s.target().x()), CGAL::to_double(s.target().y())}};
}

// The rooms' arrangement of the wall segments: a face is free when it is bounded and wider
// than a wall's body. Adds the free faces' area to `enclosed`.
Arrangement rooms_of(const std::vector<KSegment>& segments, const DxfOptions& options,
                     double& enclosed) {
  std::vector<mrpt::math::TSegment2D> lines;
  for (const auto& k : segments)
    lines.push_back(to_segment(k));
  std::vector<KSegment> exact;
  for (const auto& l : split_at_near_ends(lines))
    add_segment(l, exact);
  Arrangement rooms;
  CGAL::insert(rooms, exact.begin(), exact.end());
  for (auto f = rooms.faces_begin(); f != rooms.faces_end(); ++f) {
    const FaceMeasure m = f->is_unbounded() ? FaceMeasure{} : measure(f);
    const bool free = !f->is_unbounded() && m.width() >= options.max_wall_thickness;
    f->set_data(free ? kFree : kSolid);
    enclosed += free ? m.area : 0;
  }
  return rooms;
}

// The walls usually enclose most of the area they span; when they enclose less than half of
// their convex hull, the sides they leave open (see open_sides) are looked for, and each is
// closed by a line. (A quarter was too little: oliland's half building, its offices sealed,
// encloses 37 % with its lobby still open to the east.) Triangles are sampled at 0.4
// door_max_width, so that the short edges that bound the building's stretches (twice that) are
// narrower than a door; the widest side closed is open_side_share of the walls' smaller extent.
std::vector<mrpt::math::TSegment2D> close_open_sides(const DxfOptions& options, double enclosed,
                                                     std::vector<KSegment>& segments) {
  if (options.open_side_share <= 0 || segments.empty())
    return {};
  std::vector<mrpt::math::TSegment2D> lines;
  for (const auto& k : segments)
    lines.push_back(to_segment(k));
  if (enclosed >= 0.5 * hull_area(lines))
    return {};
  const double widest = options.open_side_share * smaller_extent(lines);
  auto sides = open_sides(lines, 0.4 * options.door_max_width, widest);
  for (const auto& side : sides)
    add_segment(side, segments);
  return sides;
}

}  // namespace

PolygonMap PolygonMap::from_drawing(const DxfDrawing& drawing, const DxfOptions& options) {
  const auto styles = wall_styles_of(drawing.walls, options.wall_style, options.max_wall_thickness);
  const WallLines lines = wall_lines(drawing, styles, options);
  const SnappedWalls walls = snapped_walls(lines, drawing, options);
  std::vector<Path> obstacles = drawing.obstacles;
  snap_and_extend(obstacles, options.snap_tolerance);

  std::vector<KSegment> wall_segments = room_walls(walls, options);
  double enclosed = 0;
  Arrangement rooms = rooms_of(wall_segments, options, enclosed);
  auto open = close_open_sides(options, enclosed, wall_segments);
  if (!open.empty())
    rooms = rooms_of(wall_segments, options, enclosed);

  // Everything that takes space out of the rooms: the areas furniture linework closes, and
  // centre-line wall bodies.
  std::vector<KSegment> obstacle_segments;
  for (const auto& p : obstacles)
    add_path_segments(p, obstacle_segments);
  Arrangement furniture;
  CGAL::insert(furniture, obstacle_segments.begin(), obstacle_segments.end());
  for (auto f = furniture.faces_begin(); f != furniture.faces_end(); ++f) {
    f->set_data(f->is_unbounded() ? kFree : kSolid);
  }
  dissolve_inner_edges(furniture);
  std::vector<KPolygon> solid_polygons;
  for (auto f = furniture.faces_begin(); f != furniture.faces_end(); ++f) {
    if (!f->is_unbounded())
      solid_polygons.push_back(polygon_of(f->outer_ccb()));
  }
  // Piers are solid inside, whatever width the rooms' arrangement gives them.
  for (std::size_t i = 0; i < walls.first_centre; ++i) {
    if (!lines.piers[i])
      continue;
    std::vector<KPoint> ring;
    for (const auto& q : walls.lines[i].points)
      ring.emplace_back(q.x, q.y);
    KPolygon pier(ring.begin(), ring.end());
    if (!pier.is_simple())
      continue;
    if (pier.is_clockwise_oriented())
      pier.reverse_orientation();
    solid_polygons.push_back(std::move(pier));
  }
  // The bodies of the joined lines, so that a corner closed by a lengthened end is solid too.
  for (std::size_t i = walls.first_centre; i < walls.lines.size(); ++i)
    add_wall_body(walls.lines[i], options.wall_thickness, solid_polygons);
  PolygonSet solids;
  solids.join(solid_polygons.begin(), solid_polygons.end());

  Arrangement free_space;
  FreeOverlay overlay;
  CGAL::overlay(rooms, solids.arrangement(), free_space, overlay);
  dissolve_inner_edges(free_space);

  std::vector<PolygonWithHoles> polygons;
  for (auto f = free_space.faces_begin(); f != free_space.faces_end(); ++f) {
    if (f->data() != kFree || f->is_unbounded())
      continue;
    PolygonWithHoles poly;
    poly.outer = ring_of(f->outer_ccb());
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) {
      poly.holes.push_back(ring_of(*h));
    }
    if (poly.area() > 0)
      polygons.push_back(std::move(poly));
  }
  if (polygons.empty()) {
    throw InputError(
        {.file = drawing.file},
        "the walls enclose no free space (" + std::to_string(wall_segments.size()) +
            " wall segments read); check that rooms are closed within [dxf] snap_tolerance and "
            "wider than [dxf] max_wall_thickness");
  }
  // Largest first, so that the main floor is polygon 0 and the order does not depend on CGAL's.
  std::sort(polygons.begin(), polygons.end(), [](const auto& a, const auto& b) {
    const double aa = a.area(), ab = b.area();
    if (aa != ab)
      return aa > ab;
    return a.outer.front().x < b.outer.front().x;
  });

  drop_sealed_pockets(polygons, open);

  std::vector<Door> doors = drawing.doors;
  // Twice the snapping distance: the wall ends a swing was drawn to were lengthened by it.
  snap_door_ends(doors, polygons, 2 * options.snap_tolerance * 1.01);
  for (const auto& g : walls.gaps) {
    if (!g.drawn_door)
      doors.push_back(g.door);
  }
  auto outlines =
      cutting_outlines(drawing.region_outlines, polygons, doors, options.max_wall_thickness);
  PolygonMap map(std::move(polygons), std::move(doors), drawing.labels, std::move(outlines));
  map.wall_styles_ = styles;
  map.open_sides_ = std::move(open);
  // The extent covers the walls too, so that the outer walls are part of the grid.
  auto cover = [&](const std::vector<Path>& paths, double pad) {
    for (const auto& p : paths) {
      for (const auto& q : p.points) {
        map.min_ = {std::min(map.min_.x, q.x - pad), std::min(map.min_.y, q.y - pad)};
        map.max_ = {std::max(map.max_.x, q.x + pad), std::max(map.max_.y, q.y + pad)};
      }
    }
  };
  cover(lines.faces, 0.0);
  cover(lines.centre_lines, options.wall_thickness / 2);
  return map;
}

}  // namespace hycar::maps
