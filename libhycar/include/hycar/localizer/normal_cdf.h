#pragma once

namespace hycar::localizer {

// The standard normal CDF through a cubic Hermite table of its values and derivatives on
// [-8, 8]: the distance filter evaluates it for every particle and reading, where std::erfc
// would dominate the update. Error below 1e-8; beyond the table it is 0 or 1 to within 7e-16.
class NormalCdf {
 public:
  static const NormalCdf& table();

  double operator()(double z) const {
    if (!(z > -kLimit))
      return z <= -kLimit ? 0.0 : 0.5;  // NaN gives 0.5: nothing known either way
    if (z >= kLimit)
      return 1.0;
    const double u = (z + kLimit) * kInvStep;
    int i = static_cast<int>(u);
    i = i < kSteps ? i : kSteps - 1;
    const double t = u - i;
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * value_[i] + (t3 - 2 * t2 + t) * kStep * slope_[i] +
           (-2 * t3 + 3 * t2) * value_[i + 1] + (t3 - t2) * kStep * slope_[i + 1];
  }

 private:
  NormalCdf();

  static constexpr double kLimit = 8.0;
  static constexpr int kSteps = 512;
  static constexpr double kStep = 2 * kLimit / kSteps;
  static constexpr double kInvStep = kSteps / (2 * kLimit);
  double value_[kSteps + 1];
  double slope_[kSteps + 1];
};

}  // namespace hycar::localizer
