#include "hycar/localizer/sonar_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "hycar/core/input_error.h"

namespace hycar::localizer {
namespace {

// Standard normal CDF through erfc, which keeps its precision in the far tails where
// 0.5 * (1 + erf(x)) would round to 0 or 1.
double phi(double x) {
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

}  // namespace

SonarModel::SonarModel(const SonarModelOptions& options, double min_range, double max_range)
    : options_(options), min_range_(min_range), max_range_(max_range) {
  options_.validate();
  if (!(min_range >= 0) || !(max_range > min_range) || !std::isfinite(max_range))
    throw std::invalid_argument("SonarModel: need 0 <= min_range < max_range, got [" +
                                std::to_string(min_range) + ", " + std::to_string(max_range) + "]");
  // sigma grows with the expected range, so its smallest value is at min_range.
  if (!(options_.sigma(min_range_) > 0))
    throw InputError({.section = "sonar_model", .key = "sigma_hit"},
                     "sigma_hit + sigma_hit_relative * min_range must be > 0 (min_range = " +
                         std::to_string(min_range_) + " m)");
  weight_sum_ = options_.z_hit + options_.z_short + options_.z_max + options_.z_rand;
  norm_step_ = (max_range_ - min_range_) / kNormSteps;
  inv_norm_step_ = 1.0 / norm_step_;
  inv_weight_sum_ = 1.0 / weight_sum_;
  z_rand_term_ = options_.z_rand * p_rand();
  norm_table_.reserve(kNormSteps + 1);
  for (int i = 0; i <= kNormSteps; ++i)
    norm_table_.push_back(exact_norms(min_range_ + i * norm_step_));
}

SonarModel::Norms SonarModel::exact_norms(double e) const {
  const double s = options_.sigma(e);
  // Truncated to what the sensor can report, so the hit part integrates to 1 over the interval.
  const double mass = phi((max_range_ - e) / s) - phi((min_range_ - e) / s);
  const double lambda = options_.lambda_short;
  // Normalised over [min_range, expected] rather than Thrun's [0, expected] so the part still
  // integrates to 1 when min_range > 0; the two agree for min_range = 0.
  const double short_mass = std::exp(-lambda * min_range_) - std::exp(-lambda * e);
  return {mass > 0 ? 1.0 / (s * std::sqrt(2 * std::numbers::pi) * mass) : 0.0,
          short_mass > 0 ? 1.0 / short_mass : 0.0};
}

double SonarModel::p_hit(double reading, double expected) const {
  const double r = clamp(reading);
  const double e = clamp(expected);
  const double z = (r - e) / options_.sigma(e);
  return norms(e).hit * std::exp(-0.5 * z * z);
}

double SonarModel::p_short(double reading, double expected) const {
  const double r = clamp(reading);
  const double e = clamp(expected);
  if (r > e || e <= min_range_)
    return 0.0;
  const double lambda = options_.lambda_short;
  return lambda * std::exp(-lambda * r) * norms(e).short_;
}

SonarModel::Reading SonarModel::prepare(double reading) const {
  const double r = clamp(reading);
  const double lambda = options_.lambda_short;
  return {r, options_.z_short * lambda * std::exp(-lambda * r),
          is_max_reading(reading) ? options_.z_max : 0.0};
}

double SonarModel::likelihood(double reading, double expected) const {
  return likelihood(prepare(reading), expected);
}

double SonarModel::log_likelihood(double reading, double expected) const {
  return std::log(likelihood(reading, expected));
}

}  // namespace hycar::localizer
