#include "hycar/maps/wall_bodies.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/ring.h"
#include "hycar/maps/segment_grid.h"
#include "hycar/maps/wall_pairing.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using plane::Box;
using plane::box_of;

// Twice the area over the perimeter: the width of a long strip.
double thickness(const Path& p) {
  const double length = ring_perimeter(p.points);
  return length > 0 ? 2 * ring_area(p.points) / length : 0.0;
}

// Strictly inside the outline: a point on it (a pier touching another) is not.
bool inside(const Path& p, const TPoint2D& q) {
  return side_of(p.points, q, 0.01) == RingSide::Inside;
}

}  // namespace

std::vector<bool> wall_bodies(const std::vector<Path>& walls, const std::vector<MapLabel>& labels,
                              double max_thickness, double max_wall_thickness) {
  std::vector<bool> body(walls.size(), false);
  // The vertices of the open wall lines, bucketed, to ask what lies inside an outline; piers
  // drawn overlapping or touching do not disqualify each other.
  std::vector<mrpt::math::TSegment2D> points;
  Box all;
  for (const Path& w : walls) {
    for (const auto& q : w.points) {
      all.add(q);
      if (!w.closed)
        points.emplace_back(q, q);
    }
  }
  const SegmentGrid grid(std::move(points), std::max(1.0, max_thickness));
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Path& p = walls[i];
    if (!p.closed || p.points.size() < 3)
      continue;
    const double t = thickness(p);
    const Box b = box_of(p.points);
    // An outline spanning half the drawing is the drawing's room or building, however thin.
    if (t <= 0 || t > max_thickness ||
        (b.max.x - b.min.x >= 0.5 * (all.max.x - all.min.x) &&
         b.max.y - b.min.y >= 0.5 * (all.max.y - all.min.y)))
      continue;
    const mrpt::math::TSegment2D diagonal{{b.min.x, b.min.y}, {b.max.x, b.max.y}};
    bool empty = true;
    for (const std::size_t k :
         grid.near(diagonal, std::max(b.max.x - b.min.x, b.max.y - b.min.y))) {
      const TPoint2D& q = grid.segments()[k].point1;
      if (b.holds(q) && inside(p, q)) {
        empty = false;
        break;
      }
    }
    for (const MapLabel& l : labels) {
      if (!empty)
        break;
      empty = !(b.holds(l.position) && inside(p, l.position));
    }
    body[i] = empty;
  }
  // An outline beside other wall lines a wall's thickness away along most of its length is the
  // inner face of a room's walls drawn as nested outlines (a ring, or rooms side by side inside
  // the building's outline), not a pier: piers stand apart, across doorways.
  std::vector<mrpt::math::TSegment2D> segments;
  std::vector<std::size_t> path_of;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    for (const auto& seg : walls[i].segments()) {
      segments.push_back(seg);
      path_of.push_back(i);
    }
  }
  const SegmentGrid lines(std::move(segments), std::max(1.0, max_wall_thickness));
  std::vector<double> paired(walls.size(), 0.0);
  for (std::size_t k = 0; k < lines.segments().size(); ++k) {
    const std::size_t i = path_of[k];
    if (body[i]) {
      paired[i] += paired_length(lines, k, max_wall_thickness,
                                 [&](std::size_t j) { return path_of[j] != i; });
    }
  }
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (body[i] && paired[i] >= 0.5 * ring_perimeter(walls[i].points))
      body[i] = false;
  }
  return body;
}

}  // namespace hycar::maps
