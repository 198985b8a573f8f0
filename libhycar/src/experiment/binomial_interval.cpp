#include "hycar/experiment/binomial_interval.h"

#include <boost/math/distributions/beta.hpp>
#include <stdexcept>

namespace hycar::experiment {

RateInterval clopper_pearson(int successes, int trials, double confidence) {
  if (trials <= 0 || successes < 0 || successes > trials)
    throw std::invalid_argument("clopper_pearson: successes must lie in 0..trials, trials > 0");
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("clopper_pearson: the confidence must lie in (0, 1)");
  const double alpha = 1 - confidence;
  const double k = successes, n = trials;
  RateInterval r;
  if (successes > 0)
    r.low = boost::math::quantile(boost::math::beta_distribution<>(k, n - k + 1), alpha / 2);
  if (successes < trials)
    r.high = boost::math::quantile(boost::math::beta_distribution<>(k + 1, n - k), 1 - alpha / 2);
  return r;
}

}  // namespace hycar::experiment
