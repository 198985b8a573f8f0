#include "hycar/localizer/normal_cdf.h"

#include <cmath>
#include <numbers>

namespace hycar::localizer {
namespace {

// erfc keeps its precision in the far tails, where 0.5 * (1 + erf(x)) rounds to 0 or 1.
double phi(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

}  // namespace

NormalCdf::NormalCdf() {
  for (int i = 0; i < kSteps; ++i) {
    const double a = phi(-kLimit + i * kStep);
    knots_[i] = {a, phi(-kLimit + (i + 1) * kStep) - a};
  }
}

const NormalCdf& NormalCdf::table() {
  static const NormalCdf t;
  return t;
}

}  // namespace hycar::localizer
