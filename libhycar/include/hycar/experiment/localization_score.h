#pragma once

#include <mrpt/math/TPose2D.h>

#include <map>
#include <string>
#include <vector>

#include "hycar/localizer/localizer.h"

namespace hycar::experiment {

// What the scorer needs to know of "correct" (issue: position error <= 5 cm and heading error
// <= 10 degrees; found = correct for at least 10 cycles in a row).
struct ScoringOptions {
  double correct_xy = 0.05;       // m
  double correct_heading = 0.17;  // rad
  int found_cycles = 10;
};

// Scores a localizer run against ground truth, cycle by cycle, into the metrics of the paper's
// Table 1. Only the experiment harness sees ground truth; the localizer never does.
class LocalizationScore {
 public:
  explicit LocalizationScore(const ScoringOptions& options) : options_(options) {}

  // One cycle: the localizer's state after its update and the true pose the readings were taken
  // at.
  void add(int cycle, const localizer::LocalizerState& state, const mrpt::math::TPose2D& truth);

  double last_error_xy() const { return last_error_xy_; }
  double last_error_theta() const { return last_error_theta_; }
  bool last_correct() const { return last_correct_; }

  // loc_* metrics. Metrics that only exist once the position was found (errors, certainty,
  // dispersion, grouped) or once a wrong pose was detected are left out otherwise, so that batch
  // summaries average them over the runs they apply to (their n says how many).
  std::map<std::string, double> metrics() const;

 private:
  struct Cycle {
    int cycle;
    double error_xy, error_theta, certainty, dispersion_xy, dispersion_theta, grouped;
    bool correct, localized, relocalizing;
  };
  ScoringOptions options_;
  std::vector<Cycle> cycles_;
  double last_error_xy_ = 0, last_error_theta_ = 0;
  bool last_correct_ = false;
};

}  // namespace hycar::experiment
