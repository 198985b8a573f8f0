#pragma once

#include <algorithm>
#include <cmath>

namespace hycar {

// The index of the cell of size `cell` holding coordinate v, for the uniform grids that bucket
// points and segments. Clamped to +-1e18 first: the cast of a value past what a long holds (a
// drawing or model far out of range; the fuzzers found both) would be undefined, and so would a
// NaN's (a model's vertex), which goes to cell 0.
inline long cell_index(double v, double cell) {
  constexpr double kMax = 1e18;
  const double index = std::floor(v / cell);
  return std::isnan(index) ? 0 : static_cast<long>(std::clamp(index, -kMax, kMax));
}

}  // namespace hycar
