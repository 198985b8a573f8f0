#include "hycar/experiment/localization_report.h"

#include <cstdio>
#include <sstream>

#include "hycar/experiment/spread.h"

namespace hycar::experiment {
namespace {

std::string mean_sd(const std::map<std::string, std::vector<double>>& values,
                    const std::string& key, int digits) {
  const auto it = values.find(key);
  if (it == values.end() || it->second.empty())
    return "–";
  const Spread m = spread_of(it->second);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f ± %.*f", digits, m.mean, digits, m.sd);
  return buf;
}

std::string count_of(const std::map<std::string, std::vector<double>>& values,
                     const std::string& key) {
  const auto it = values.find(key);
  int n = 0;
  if (it != values.end()) {
    for (double x : it->second)
      n += x > 0.5 ? 1 : 0;
  }
  return std::to_string(n);
}

}  // namespace

std::string localization_report(const std::string& scenario,
                                const std::map<std::string, std::vector<double>>& values,
                                int runs) {
  std::ostringstream o;
  o << "# Localization: " << scenario << "\n\n"
    << "Mean ± sd over the runs; errors, certainty, dispersion and grouped over the cycles from "
       "the correct position's finding on, in the runs that found it. Correct: position and "
       "heading error within [localizer] correct_xy and correct_heading_deg; found: correct for "
       "found_cycles cycles in a row.\n\n"
    << "| Runs | Converged | Cycles until correct position found | Cycles with correct position "
       "| Position error (cm) | Heading error (deg) | Certainty | Dispersion (cm) | Dispersion "
       "(deg) | Grouped | Cycle wrong pose detected | Cycle recovered |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|\n"
    << "| " << runs << " | " << count_of(values, "loc_converged") << "/" << runs << " | "
    << mean_sd(values, "loc_found_cycle", 1) << " | " << mean_sd(values, "loc_correct_cycles", 1)
    << " | " << mean_sd(values, "loc_error_xy_cm", 2) << " | "
    << mean_sd(values, "loc_error_theta_deg", 2) << " | " << mean_sd(values, "loc_certainty", 3)
    << " | " << mean_sd(values, "loc_dispersion_xy_cm", 2) << " | "
    << mean_sd(values, "loc_dispersion_theta_deg", 2) << " | " << mean_sd(values, "loc_grouped", 3)
    << " | " << mean_sd(values, "loc_detect_cycle", 1) << " | "
    << mean_sd(values, "loc_recover_cycle", 1) << " |\n\n"
    << "The paper's Table 1 (10 runs of 2700 cycles): local 0 / 2700, global 674.4 / 2025.5, "
       "re-localization 681.8 / 2018.2 (cycles until found / cycles with correct position); "
       "navigation runs kept 2.16 cm mean error, 98 % certainty, 0.73 cm dispersion, 91 % "
       "grouped.\n";
  return o.str();
}

}  // namespace hycar::experiment
