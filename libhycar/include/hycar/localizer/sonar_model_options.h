#pragma once

#include <string>

#include "hycar/config/section_schema.h"

namespace hycar::localizer {

enum class FilterWhen { Localized, Always };

// [sonar_model]: the beam mixture that scores a sonar reading against an expected range, and the
// distance filter that leaves out readings an unmapped obstacle probably caused.
struct SonarModelOptions {
  double z_hit = 0.8;
  double z_short = 0.1;
  double z_max = 0.05;
  double z_rand = 0.05;
  double sigma_hit = 0.02;
  double sigma_hit_relative = 0.05;
  double lambda_short = 5.0;
  double max_range_tolerance = 0.005;
  double gamma = 0.99;
  FilterWhen filter_when = FilterWhen::Localized;

  // sigma_hit + sigma_hit_relative * expected: sonar error grows with distance.
  double sigma(double expected) const { return sigma_hit + sigma_hit_relative * expected; }

  // The checks a per-key range cannot express (and the per-key ones again, for options built in
  // code rather than loaded); throws InputError naming [sonar_model] and the offending key.
  void validate() const;

  static const config::SectionSchema<SonarModelOptions>& schema();
};

}  // namespace hycar::localizer
