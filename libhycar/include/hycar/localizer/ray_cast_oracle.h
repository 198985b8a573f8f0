#pragma once

#include <cstddef>

#include "hycar/localizer/distance_field.h"
#include "hycar/localizer/range_oracle.h"

namespace hycar::maps {
class GridMap;
}

namespace hycar::localizer {

// Expected ranges of a single beam (aperture 0), cast through the grid at query time from the
// exact point along the exact heading. For long-range lasers, where ExpectedRangeTable either
// does not fit (a table per cell and heading) or snaps a beam to the nearest of its headings,
// which at 72 headings moves a wall 20 m away by up to 0.9 m sideways.
//
// The cast sphere-traces over a distance transform of the grid (steps as long as the nearest
// occupied cell allows) and walks cell by cell near obstacles, so it stops at the very cell
// boundary the beam enters: exact against the grid's cells, like the table along its rays.
class RayCastOracle final : public RangeOracle {
 public:
  // Throws InputError ([localizer] max_range) unless max_range is finite and > 0.
  RayCastOracle(const maps::GridMap& grid, double max_range);

  // Distance to the first occupied cell, capped at max_range; 0 for a point in an occupied
  // cell, outside the grid, or non-finite input.
  double expected(double x, double y, double heading) const override;

  double max_range() const { return max_range_; }
  std::size_t bytes() const override;

 private:
  DistanceField field_;
  double resolution_ = 0;
  double x_min_ = 0;
  double y_min_ = 0;
  double max_range_ = 0;
};

}  // namespace hycar::localizer
