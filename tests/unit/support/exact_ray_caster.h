#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPolygon2D.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "hycar/maps/polygon_map.h"

namespace hycar::test {

// Ranges measured against the polygon map's edges in closed form (ray-segment intersection),
// with no grid: readings for tests of code that ray-casts on the grid itself, so that a bug in
// the grid's ray caster does not cancel out of the comparison. The cost is the grid's own
// rasterisation error, up to a cell, between what this caster and the grid-based one see.
class ExactRayCaster {
 public:
  explicit ExactRayCaster(const maps::PolygonMap& walls) {
    for (const auto& piece : walls.free_space()) {
      add_ring(piece.outer);
      for (const auto& hole : piece.holes)
        add_ring(hole);
    }
  }

  // Distance from (x, y) along `heading` to the first edge, or `max_range` when none is nearer.
  double range(double x, double y, double heading, double max_range) const {
    const double dx = std::cos(heading), dy = std::sin(heading);
    double nearest = max_range;
    for (const auto& [a, b] : edges_) {
      // (x, y) + t (dx, dy) = a + u (b - a), t > 0, u in [0, 1].
      const double ex = b.x - a.x, ey = b.y - a.y;
      const double denominator = dx * ey - dy * ex;
      if (denominator == 0)
        continue;  // parallel: a grazing ray meets the edges at its ends
      const double wx = a.x - x, wy = a.y - y;
      const double t = (wx * ey - wy * ex) / denominator;
      const double u = (wx * dy - wy * dx) / denominator;
      if (t > 0 && u >= 0 && u <= 1)
        nearest = std::min(nearest, t);
    }
    return nearest;
  }

 private:
  void add_ring(const mrpt::math::TPolygon2D& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      edges_.emplace_back(ring[i], ring[(i + 1) % ring.size()]);
  }

  std::vector<std::pair<mrpt::math::TPoint2D, mrpt::math::TPoint2D>> edges_;
};

}  // namespace hycar::test
