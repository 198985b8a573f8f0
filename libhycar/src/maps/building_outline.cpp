#include "hycar/maps/building_outline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/ring.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using plane::Box;
using plane::box_of;

// Whether most of the outline's vertices lie on the walls, within `reach` of a wall line: the
// outline of the building, not of its roof or of the plot around it.
bool on_walls(const Path& outline, const DxfDrawing& d, double reach) {
  std::vector<mrpt::math::TSegment2D> lines;
  for (const auto* paths : {&d.walls, &d.centerline_walls}) {
    for (const Path& p : *paths) {
      const auto s = p.segments();
      lines.insert(lines.end(), s.begin(), s.end());
    }
  }
  const SegmentGrid grid(std::move(lines), std::max(1.0, reach));
  std::size_t on = 0;
  for (const auto& q : outline.points) {
    for (const std::size_t k : grid.near({q, q}, reach)) {
      const auto& s = grid.segments()[k];
      if (plane::distance_to_segment(q, s.point1, s.point2) <= reach) {
        ++on;
        break;
      }
    }
  }
  return 2 * on >= outline.points.size();
}

}  // namespace

void adopt_building_outline(DxfDrawing& d, double reach) {
  if (d.unassigned_outlines.empty())
    return;
  Box walls;
  std::size_t vertices = 0;
  for (const auto* paths : {&d.walls, &d.centerline_walls}) {
    for (const Path& p : *paths) {
      for (const auto& q : p.points)
        walls.add(q);
      vertices += p.points.size();
    }
  }
  if (walls.empty())
    return;
  const double slack =
      std::max(1.0, 0.02 * std::max(walls.max.x - walls.min.x, walls.max.y - walls.min.y));
  const Path* best = nullptr;
  for (const Path& o : d.unassigned_outlines) {
    const Box b = box_of(o.points);
    if (std::abs(b.min.x - walls.min.x) > slack || std::abs(b.max.x - walls.max.x) > slack ||
        std::abs(b.min.y - walls.min.y) > slack || std::abs(b.max.y - walls.max.y) > slack)
      continue;
    std::size_t held = 0;
    for (const auto* paths : {&d.walls, &d.centerline_walls}) {
      for (const Path& p : *paths) {
        for (const auto& q : p.points)
          held += side_of(o.points, q, 0.01) != RingSide::Outside ? 1 : 0;
      }
    }
    if (held < 0.9 * static_cast<double>(vertices) || !on_walls(o, d, reach))
      continue;
    if (!best || ring_area(o.points) > ring_area(best->points))
      best = &o;
  }
  if (!best)
    return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "layer %s: a closed outline around the walls, %.0f m2",
                best->layer.c_str(), ring_area(best->points));
  d.building_outline = buf;
  d.walls.push_back(*best);
}

}  // namespace hycar::maps
