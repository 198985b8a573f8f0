#pragma once

#include <algorithm>

namespace hycar::localizer {

// The standard normal CDF by linear interpolation in a table of 4096 steps on [-8, 8]: the
// distance filter evaluates it for every particle and reading, where std::erfc would dominate
// the update, and where a cubic's dependency chain still cost a fifth of it. Error below 5e-7
// (h^2 / 8 times the largest |Phi''|), far finer than a threshold such as gamma = 0.99 needs;
// beyond the table it is 0 or 1 to within 7e-16.
class NormalCdf {
 public:
  static const NormalCdf& table();

  double operator()(double z) const {
    if (!(z > -kLimit))
      return z <= -kLimit ? 0.0 : 0.5;  // NaN gives 0.5: nothing known either way
    if (z >= kLimit)
      return 1.0;
    const double u = (z + kLimit) * kInvStep;
    const int i = std::min(static_cast<int>(u), kSteps - 1);
    // Value and slope side by side: one cache line per evaluation.
    const Knot& k = knots_[i];
    return k.value + (u - i) * k.delta;
  }

  static constexpr double kLimit = 8.0;

 private:
  NormalCdf();

  struct Knot {
    double value;  // Phi at the knot
    double delta;  // Phi at the next knot minus value
  };
  static constexpr int kSteps = 4096;
  static constexpr double kStep = 2 * kLimit / kSteps;
  static constexpr double kInvStep = kSteps / (2 * kLimit);
  Knot knots_[kSteps];
};

}  // namespace hycar::localizer
