#include "hycar/experiment/spread.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hycar::experiment {

Spread spread_of(const std::vector<double>& v) {
  if (v.empty())
    throw std::invalid_argument("spread_of: no values");
  Spread s;
  s.n = v.size();
  for (double x : v)
    s.mean += x;
  s.mean /= static_cast<double>(s.n);
  double var = 0;
  for (double x : v)
    var += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(var / static_cast<double>(s.n - 1)) : 0.0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}

}  // namespace hycar::experiment
