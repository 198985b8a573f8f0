#include "hycar/localizer/sonar_model_options.h"

#include <cmath>

#include "hycar/core/input_error.h"

namespace hycar::localizer {
namespace {

constexpr const char* kSection = "sonar_model";

[[noreturn]] void reject(const std::string& key, const std::string& problem) {
  throw InputError({.section = kSection, .key = key}, problem);
}

}  // namespace

void SonarModelOptions::validate() const {
  const std::pair<const char*, double> weights[] = {
      {"z_hit", z_hit}, {"z_short", z_short}, {"z_max", z_max}, {"z_rand", z_rand}};
  double sum = 0;
  for (const auto& [key, w] : weights) {
    // `!(w >= 0)` also catches NaN.
    if (!(w >= 0))
      reject(key, "mixture weight must be >= 0");
    sum += w;
  }
  if (!(sum > 0) || !std::isfinite(sum))
    reject("z_hit",
           "mixture weights z_hit + z_short + z_max + z_rand must sum to a positive number");
  if (!(sigma_hit >= 0))
    reject("sigma_hit", "must be >= 0");
  if (!(sigma_hit_relative >= 0))
    reject("sigma_hit_relative", "must be >= 0");
  // The sensor's minimum range is not known here, so only a sigma that is zero at every range is
  // caught; SonarModel checks sigma at the actual minimum range.
  if (!(sigma_hit + sigma_hit_relative > 0))
    reject("sigma_hit",
           "sigma_hit and sigma_hit_relative are both 0: the hit Gaussian has no width");
  if (!(lambda_short > 0))
    reject("lambda_short", "must be > 0");
  if (!(max_range_tolerance >= 0))
    reject("max_range_tolerance", "must be >= 0");
  if (!(gamma > 0 && gamma < 1))
    reject("gamma", "must be in (0, 1)");
}

const config::SectionSchema<SonarModelOptions>& SonarModelOptions::schema() {
  using config::Range;
  static const config::SectionSchema<SonarModelOptions> s{
      "sonar_model",
      "Sonar beam model (hit / short / max / random mixture) and the distance filter",
      {
          {"z_hit", &SonarModelOptions::z_hit, "", Range::at_least(0),
           "mixture weight of the Gaussian around the expected range"},
          {"z_short", &SonarModelOptions::z_short, "", Range::at_least(0),
           "mixture weight of unexpected short readings (unmapped obstacles)"},
          {"z_max", &SonarModelOptions::z_max, "", Range::at_least(0),
           "mixture weight of max-range readings (missed echoes)"},
          {"z_rand", &SonarModelOptions::z_rand, "", Range::at_least(0),
           "mixture weight of uniform random readings"},
          {"sigma_hit", &SonarModelOptions::sigma_hit, "m", Range::at_least(0),
           "constant part of the hit Gaussian's standard deviation"},
          {"sigma_hit_relative", &SonarModelOptions::sigma_hit_relative, "fraction",
           Range::at_least(0),
           "part of the hit standard deviation proportional to the expected range"},
          {"lambda_short", &SonarModelOptions::lambda_short, "1/m", Range::above(0),
           "decay rate of the short-reading exponential"},
          {"max_range_tolerance", &SonarModelOptions::max_range_tolerance, "m", Range::at_least(0),
           "readings within this of the maximum range count as max readings"},
          {"gamma", &SonarModelOptions::gamma, "", Range::open(0, 1),
           "distance filter: readings whose probability of being short exceeds this are left out"},
          {"filter_when",
           config::enum_member<&SonarModelOptions::filter_when>(),
           "",
           {},
           "localized: run the distance filter only once localized (paper); always: every update",
           {"localized", "always"}},
      }};
  return s;
}

}  // namespace hycar::localizer
