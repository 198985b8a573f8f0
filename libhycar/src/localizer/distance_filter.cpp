#include "hycar/localizer/distance_filter.h"

#include <cmath>
#include <stdexcept>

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
  for (std::size_t i = 0; i < n; ++i) {
    const SonarModel& model = *models[i];
    if (model.is_max_reading(readings[i]))
      continue;
    double p = 0;
    for (std::size_t k = 0; k < particles; ++k) {
      if (weights[k] > 0)
        p += weights[k] * model.prob_shorter(readings[i], expected[k * n + i]);
    }
    d.p_short[i] = p / weight_sum;
    d.keep[i] = d.p_short[i] <= gamma;
  }
  return d;
}

}  // namespace hycar::localizer
