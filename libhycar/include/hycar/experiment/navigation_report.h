#pragma once

#include <map>
#include <string>
#include <vector>

namespace hycar::experiment {

// One navigation batch's figures, as the paper's §4 reports them and beyond: each from the runs'
// metrics (metric name -> one value per finished run).
struct NavigationSummary {
  int runs = 0;
  int successes = 0;       // runs that reached every goal of their mission
  double success_low = 0;  // 95 % Clopper–Pearson interval of the success rate
  double success_high = 1;
  int collisions = 0;           // contacts, all
  int collisions_by_robot = 0;  // those the robot drove into
  int runs_with_collisions = 0;
  double error_cm = 0;  // mean position error over the runs' cycles
  double certainty = 0, dispersion_cm = 0, grouped = 0;
  double goal_time_s = 0;       // mean time to a goal reached
  double path_ratio = 0;        // distance driven over the first plan's length, mean
  double replans = 0;           // mean per run
  double min_clearance_cm = 0;  // the smallest over all runs
};

NavigationSummary summarize_navigation(const std::map<std::string, std::vector<double>>& values);

// REPORT.md of a navigation batch: the summary as a table, with the paper's figures beside.
std::string navigation_report(const std::string& scenario, const NavigationSummary& summary);

}  // namespace hycar::experiment
