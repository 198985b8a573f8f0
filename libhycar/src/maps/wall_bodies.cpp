#include "hycar/maps/wall_bodies.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  bool holds(const TPoint2D& p) const { return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1; }
};

Box box_of(const Path& p) {
  Box b;
  for (const auto& q : p.points) {
    b.x0 = std::min(b.x0, q.x);
    b.x1 = std::max(b.x1, q.x);
    b.y0 = std::min(b.y0, q.y);
    b.y1 = std::max(b.y1, q.y);
  }
  return b;
}

// Strictly inside the ring (even-odd rule); a point on it counts as outside.
bool inside(const std::vector<TPoint2D>& ring, const TPoint2D& p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const TPoint2D& a = ring[i];
    const TPoint2D& b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      in = !in;
  }
  return in;
}

double thickness(const Path& p) {
  double area2 = 0, perimeter = 0;
  const std::size_t n = p.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const TPoint2D& a = p.points[i];
    const TPoint2D& b = p.points[(i + 1) % n];
    area2 += a.x * b.y - b.x * a.y;
    perimeter += std::hypot(b.x - a.x, b.y - a.y);
  }
  return perimeter > 0 ? std::abs(area2) / perimeter : 0.0;
}

}  // namespace

std::vector<bool> wall_bodies(const std::vector<Path>& walls, const std::vector<MapLabel>& labels,
                              double max_thickness) {
  std::vector<bool> body(walls.size(), false);
  // Every vertex of the walls, bucketed, to ask what lies inside an outline.
  std::vector<mrpt::math::TSegment2D> points;
  std::vector<std::size_t> owner;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    for (const auto& q : walls[i].points) {
      points.emplace_back(q, q);
      owner.push_back(i);
    }
  }
  const SegmentGrid grid(std::move(points), std::max(1.0, max_thickness));
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Path& p = walls[i];
    if (!p.closed || p.points.size() < 3)
      continue;
    const double t = thickness(p);
    if (t <= 0 || t > max_thickness)
      continue;
    const Box b = box_of(p);
    const mrpt::math::TSegment2D diagonal{{b.x0, b.y0}, {b.x1, b.y1}};
    bool empty = true;
    for (const std::size_t k : grid.near(diagonal, std::max(b.x1 - b.x0, b.y1 - b.y0))) {
      const TPoint2D& q = grid.segments()[k].point1;
      if (owner[k] != i && b.holds(q) && inside(p.points, q)) {
        empty = false;
        break;
      }
    }
    for (const MapLabel& l : labels) {
      if (!empty)
        break;
      empty = !(b.holds(l.position) && inside(p.points, l.position));
    }
    body[i] = empty;
  }
  // An outline inside another closed outline is the inner face of a wall drawn as two nested
  // rings around a room, not a pier.
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (!body[i])
      continue;
    const TPoint2D& q = walls[i].points.front();
    for (std::size_t j = 0; j < walls.size() && body[i]; ++j) {
      const Path& o = walls[j];
      if (j != i && o.closed && o.points.size() >= 3 && box_of(o).holds(q) && inside(o.points, q))
        body[i] = false;
    }
  }
  return body;
}

}  // namespace hycar::maps
