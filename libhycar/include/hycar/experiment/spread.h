#pragma once

#include <cstddef>
#include <vector>

namespace hycar::experiment {

// A metric over the runs of a batch: mean, sample standard deviation (0 for a single run),
// extremes and count.
struct Spread {
  double mean = 0, sd = 0, min = 0, max = 0;
  std::size_t n = 0;
};

// Throws std::invalid_argument for no values.
Spread spread_of(const std::vector<double>& values);

}  // namespace hycar::experiment
