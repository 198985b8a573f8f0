#include "hycar/localizer/normal_cdf.h"

#include <cmath>
#include <numbers>

namespace hycar::localizer {

NormalCdf::NormalCdf() {
  for (int i = 0; i <= kSteps; ++i) {
    const double z = -kLimit + i * kStep;
    // erfc keeps its precision in the far tails, where 0.5 * (1 + erf(x)) rounds to 0 or 1.
    value_[i] = 0.5 * std::erfc(-z / std::numbers::sqrt2);
    slope_[i] = std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi);
  }
}

const NormalCdf& NormalCdf::table() {
  static const NormalCdf t;
  return t;
}

}  // namespace hycar::localizer
