#include "hycar/maps/room_outlines.h"

#include <algorithm>
#include <cmath>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using mrpt::math::TPolygon2D;
using mrpt::math::TSegment2D;

void add_ring(const TPolygon2D& ring, std::vector<TSegment2D>& out) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const TPoint2D& a = ring[i];
    const TPoint2D& b = ring[(i + 1) % ring.size()];
    if (a != b)
      out.emplace_back(a, b);
  }
}

bool near_any(const SegmentGrid& grid, const TPoint2D& p, double reach) {
  for (const std::size_t k : grid.near({p, p}, reach)) {
    if (grid.segments()[k].distance(p) <= reach)
      return true;
  }
  return false;
}

// Every point of the ring, at steps of reach / 2, within reach of a boundary or door line.
bool runs_along(const TPolygon2D& ring, const SegmentGrid& grid, double reach) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const TPoint2D& a = ring[i];
    const TPoint2D& b = ring[(i + 1) % ring.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const auto steps = static_cast<std::size_t>(std::ceil(len / (reach / 2)));
    for (std::size_t k = 0; k <= steps; ++k) {
      const double t = steps == 0 ? 0.0 : static_cast<double>(k) / static_cast<double>(steps);
      if (!near_any(grid, {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, reach))
        return false;
    }
  }
  return true;
}

}  // namespace

std::vector<TPolygon2D> cutting_outlines(const std::vector<Path>& outlines,
                                         const std::vector<PolygonWithHoles>& free,
                                         const std::vector<Door>& doors, double reach) {
  std::vector<TPolygon2D> rings;
  for (const Path& p : outlines) {
    if (!p.closed || p.points.size() < 3)
      continue;
    TPolygon2D ring;
    ring.assign(p.points.begin(), p.points.end());
    rings.push_back(std::move(ring));
  }
  if (rings.empty() || reach <= 0)
    return rings;
  std::vector<TSegment2D> lines;
  for (const PolygonWithHoles& poly : free) {
    add_ring(poly.outer, lines);
    for (const TPolygon2D& h : poly.holes)
      add_ring(h, lines);
  }
  for (const Door& d : doors) {
    if (d.opening.point1 != d.opening.point2)
      lines.push_back(d.opening);
  }
  const SegmentGrid grid(std::move(lines), std::max(reach, 0.25));
  std::erase_if(rings, [&](const TPolygon2D& ring) { return runs_along(ring, grid, reach); });
  return rings;
}

}  // namespace hycar::maps
