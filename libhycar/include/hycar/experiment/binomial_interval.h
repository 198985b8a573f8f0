#pragma once

namespace hycar::experiment {

// A two-sided confidence interval for a success rate.
struct RateInterval {
  double low = 0, high = 1;
};

// The Clopper–Pearson ("exact") interval of `successes` out of `trials` at `confidence` (0.95:
// 95 %), from the beta distribution's quantiles: conservative, so that 100 successes of 100 say
// the rate is at least 96.4 %, not that it is 1. Throws std::invalid_argument for no trials,
// successes outside 0..trials or a confidence outside (0, 1).
RateInterval clopper_pearson(int successes, int trials, double confidence = 0.95);

}  // namespace hycar::experiment
