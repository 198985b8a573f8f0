#include "sealed_pockets.h"

#include <algorithm>

#include "hycar/maps/plane_vector.h"

namespace hycar::maps {
namespace {

bool ring_runs_along(const mrpt::math::TPolygon2D& ring, const mrpt::math::TSegment2D& side) {
  const mrpt::math::TPoint2D mid{(side.point1.x + side.point2.x) / 2,
                                 (side.point1.y + side.point2.y) / 2};
  const double eps = 1e-6 * std::max(1.0, side.length());
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (plane::distance_to_segment(mid, ring[i], ring[(i + 1) % ring.size()]) <= eps)
      return true;
  }
  return false;
}

}  // namespace

void drop_sealed_pockets(std::vector<PolygonWithHoles>& polygons,
                         const std::vector<mrpt::math::TSegment2D>& closings) {
  if (closings.empty() || polygons.size() < 2)
    return;
  const auto pocket = [&](const PolygonWithHoles& p) {
    return std::any_of(closings.begin(), closings.end(),
                       [&](const auto& side) { return ring_runs_along(p.outer, side); });
  };
  polygons.erase(std::remove_if(polygons.begin() + 1, polygons.end(), pocket), polygons.end());
}

}  // namespace hycar::maps
