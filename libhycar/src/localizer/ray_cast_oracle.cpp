#include "hycar/localizer/ray_cast_oracle.h"

#include <cmath>

#include "hycar/core/input_error.h"
#include "hycar/maps/grid_map.h"

namespace hycar::localizer {

RayCastOracle::RayCastOracle(const maps::GridMap& grid, double max_range)
    : field_(grid),
      resolution_(grid.resolution()),
      x_min_(grid.x_min()),
      y_min_(grid.y_min()),
      max_range_(max_range) {
  if (!(max_range > 0) || !std::isfinite(max_range))
    throw InputError({.section = "localizer", .key = "max_range"}, "must be a finite number > 0");
}

double RayCastOracle::expected(double x, double y, double heading) const {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(heading))
    return 0;
  const double ox = (x - x_min_) / resolution_ + 1;
  const double oy = (y - y_min_) / resolution_ + 1;
  if (!(ox >= 1 && oy >= 1 && ox < field_.width() - 1 && oy < field_.height() - 1))
    return 0;
  if (!field_.is_free(static_cast<int>(ox), static_cast<int>(oy)))
    return 0;
  const double limit = max_range_ / resolution_;
  return field_.march(ox, oy, std::cos(heading), std::sin(heading), limit) * resolution_;
}

std::size_t RayCastOracle::bytes() const {
  return field_.bytes();
}

}  // namespace hycar::localizer
