#include "hycar/localizer/distance_filter.h"

#include <cmath>
#include <stdexcept>

#include "hycar/localizer/normal_cdf.h"

namespace hycar::localizer {

FilterDecision distance_filter(const std::vector<double>& readings,
                               const std::vector<std::vector<double>>& expected,
                               const std::vector<double>& weights, const SonarModel& model,
                               double gamma) {
  if (!(gamma > 0 && gamma < 1))
    throw std::invalid_argument("distance_filter: gamma must be in (0, 1)");
  if (weights.size() != expected.size())
    throw std::invalid_argument("distance_filter: one weight per particle expected");
  double weight_sum = 0;
  for (double w : weights) {
    if (!(w >= 0) || !std::isfinite(w))
      throw std::invalid_argument("distance_filter: weights must be finite and >= 0");
    weight_sum += w;
  }
  if (!(weight_sum > 0))
    throw std::invalid_argument("distance_filter: weights must have a positive sum");
  for (const auto& row : expected) {
    if (row.size() != readings.size())
      throw std::invalid_argument("distance_filter: one expected range per reading and particle");
  }

  std::vector<float> flat;
  flat.reserve(expected.size() * readings.size());
  for (const auto& row : expected)
    flat.insert(flat.end(), row.begin(), row.end());
  return distance_filter(readings, flat.data(), weights.data(), weights.size(),
                         std::vector<const SonarModel*>(readings.size(), &model), gamma);
}

FilterDecision distance_filter(const std::vector<double>& readings, const float* expected,
                               const double* weights, std::size_t particles,
                               const std::vector<const SonarModel*>& models, double gamma) {
  if (!(gamma > 0 && gamma < 1))
    throw std::invalid_argument("distance_filter: gamma must be in (0, 1)");
  const std::size_t n = readings.size();
  double weight_sum = 0;
  for (std::size_t k = 0; k < particles; ++k)
    weight_sum += weights[k];
  FilterDecision d;
  d.keep.assign(n, true);
  d.p_short.assign(n, 0.0);
  // Max-range readings cannot be short; the rest accumulate particle by particle, which reads
  // the [particle][sensor] layout in order.
  std::vector<std::size_t> tested;
  for (std::size_t i = 0; i < n; ++i) {
    if (!models[i]->is_max_reading(readings[i]))
      tested.push_back(i);
  }
  std::vector<double> sums(n, 0.0);
  const NormalCdf& cdf = NormalCdf::table();
  const auto accumulate = [&](const auto& model_of) {
    // Through a restrict pointer: a sum stored might otherwise be a field of the model, which
    // then would be reloaded for every reading.
    double* __restrict sum = sums.data();
    for (std::size_t k = 0; k < particles; ++k) {
      const double w = weights[k];
      if (!(w > 0))
        continue;
      const float* e = expected + k * n;
      for (std::size_t i : tested)
        sum[i] += w * model_of(i).prob_shorter(readings[i], e[i], cdf);
    }
  };
  // One kind of sensor, as on most robots: its model stays in registers for the whole loop.
  const SonarModel* shared = tested.empty() ? nullptr : models[tested.front()];
  for (std::size_t i : tested)
    shared = models[i] == shared ? shared : nullptr;
  if (shared)
    accumulate([shared](std::size_t) -> const SonarModel& { return *shared; });
  else
    accumulate([&](std::size_t i) -> const SonarModel& { return *models[i]; });
  for (std::size_t i : tested) {
    d.p_short[i] = sums[i] / weight_sum;
    d.keep[i] = d.p_short[i] <= gamma;
  }
  return d;
}

}  // namespace hycar::localizer
