#include "hycar/experiment/navigation_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "hycar/experiment/binomial_interval.h"

namespace hycar::experiment {
namespace {

using Values = std::map<std::string, std::vector<double>>;

const std::vector<double>& of(const Values& values, const std::string& key) {
  static const std::vector<double> none;
  const auto it = values.find(key);
  return it == values.end() ? none : it->second;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v)
    s += x;
  return s;
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : sum(v) / static_cast<double>(v.size());
}

// The localizer's figures are means over each run's cycles from the finding of the correct
// position on; over the batch they are weighted by those cycles, so that they are means over all
// the batch's cycles, as the paper's are.
double over_cycles(const Values& values, const std::string& key) {
  const auto& v = of(values, key);
  const auto& w = of(values, "loc_cycles_after_found");
  if (w.size() != v.size())
    return mean(v);
  double total = 0, weight = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    total += v[i] * w[i];
    weight += w[i];
  }
  return weight > 0 ? total / weight : 0.0;
}

int count_positive(const std::vector<double>& v) {
  return static_cast<int>(std::count_if(v.begin(), v.end(), [](double x) { return x > 0.5; }));
}

}  // namespace

NavigationSummary summarize_navigation(const Values& values) {
  NavigationSummary s;
  const auto& success = of(values, "nav_success");
  s.runs = static_cast<int>(success.size());
  s.successes = count_positive(success);
  if (s.runs > 0) {
    const RateInterval ci = clopper_pearson(s.successes, s.runs);
    s.success_low = ci.low;
    s.success_high = ci.high;
  }
  s.collisions = static_cast<int>(sum(of(values, "collisions")));
  s.collisions_by_robot = static_cast<int>(sum(of(values, "collisions_by_robot")));
  s.runs_with_collisions = count_positive(of(values, "collisions"));
  s.error_cm = over_cycles(values, "loc_error_xy_cm");
  s.certainty = over_cycles(values, "loc_certainty");
  s.dispersion_cm = over_cycles(values, "loc_dispersion_xy_cm");
  s.grouped = over_cycles(values, "loc_grouped");
  s.goal_time_s = mean(of(values, "nav_goal_time_s"));
  s.path_ratio = mean(of(values, "nav_path_ratio"));
  s.replans = mean(of(values, "nav_replans"));
  const auto& clearance = of(values, "nav_min_clearance_m");
  s.min_clearance_cm =
      clearance.empty() ? 0.0 : 100 * *std::min_element(clearance.begin(), clearance.end());
  return s;
}

std::string navigation_report(const std::string& scenario, const NavigationSummary& s) {
  char row[768];
  std::snprintf(row, sizeof row,
                "| %d | %d/%d (%.1f %%; 95 %% CI %.1f–%.1f %%) | %d in %d runs | %d | %.2f | "
                "%.1f %% | %.2f | %.1f %% | %.1f | %.2f | %.1f | %.1f |\n",
                s.runs, s.successes, s.runs, s.runs > 0 ? 100.0 * s.successes / s.runs : 0.0,
                100 * s.success_low, 100 * s.success_high, s.collisions, s.runs_with_collisions,
                s.collisions_by_robot, s.error_cm, 100 * s.certainty, s.dispersion_cm,
                100 * s.grouped, s.goal_time_s, s.path_ratio, s.replans, s.min_clearance_cm);
  std::ostringstream o;
  o << "# Navigation: " << scenario << "\n\n"
    << "Success: the run reached every goal of its mission, with a 95 % Clopper–Pearson "
       "interval. Collisions: every contact, and those the robot drove into (its own velocity at "
       "the contact point closing on the other body); the rest are moving obstacles driving "
       "into the robot. The localizer's figures are means over the cycles of all runs, from "
       "the correct position's finding on; the dispersion is the weighted RMS distance of the "
       "particles to the estimate. Path: distance driven over the length of the goal's first "
       "plan. Clearance: the smallest true gap between the footprint and anything, over all "
       "runs.\n\n"
    << "| Runs | Success | Collisions | By the robot | Position error (cm) | Certainty | "
       "Dispersion (cm) | Grouped | Time to goal (s) | Path / plan | Re-plans | Smallest "
       "clearance (cm) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|\n"
    << row << "\n"
    << "The paper's navigation runs (§4): 2.16 cm mean position error, 98 % certainty, 0.73 cm "
       "dispersion, 91 % grouped.\n";
  return o.str();
}

}  // namespace hycar::experiment
