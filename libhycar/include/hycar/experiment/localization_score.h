#pragma once

#include <mrpt/math/TPose2D.h>

#include <map>
#include <string>
#include <vector>

#include "hycar/localizer/localizer.h"

namespace hycar::experiment {

// A fault injected into the run, over the cycles [onset, end): the scorer measures how the
// localizer met it.
struct FaultWindow {
  std::string name;
  int onset = 0;
  int end = 0;
};

// What the scorer needs to know of "correct" (issue: position error <= 5 cm and heading error
// <= 10 degrees; found = correct for at least 10 cycles in a row), and the run's faults.
struct ScoringOptions {
  double correct_xy = 0.05;       // m
  double correct_heading = 0.17;  // rad
  int found_cycles = 10;
  std::vector<FaultWindow> faults = {};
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
  // summaries average them over the runs they apply to (their n says how many). Then the
  // fault_* metrics of each of the run's faults (add_fault_metrics).
  std::map<std::string, double> metrics() const;

 private:
  // Per fault NAME, fault_NAME_*: the largest position error during it (max_error_during_cm);
  // the cycles from its onset until the localizer first said it was not localized or restarted
  // (detect_cycles, left out when it never did); whether, and how many cycles after the fault's
  // end, the pose was correct for found_cycles in a row (recovered, recover_cycles); and the
  // largest error from then to the run's end (max_error_after_cm).
  void add_fault_metrics(std::map<std::string, double>& m) const;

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
