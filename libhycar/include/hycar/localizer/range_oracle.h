#pragma once

#include <cstddef>

namespace hycar::localizer {

// What a sensor of one kind (aperture and range limits fixed) should read from a point of the
// known map looking along a heading. The particle filter asks it for every particle and sensor
// in each update, so implementations answer from precomputed data.
class RangeOracle {
 public:
  virtual ~RangeOracle() = default;
  // Expected range in m, at most the sensor's max range; 0 when the point is not in free space.
  virtual double expected(double x, double y, double heading) const = 0;
  // Memory the oracle keeps, in bytes, for reports against memory caps.
  virtual std::size_t bytes() const = 0;
};

}  // namespace hycar::localizer
