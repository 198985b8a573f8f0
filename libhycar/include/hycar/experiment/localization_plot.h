#pragma once

#include <filesystem>
#include <vector>

namespace hycar::experiment {

// A batch of localization runs drawn as one PNG: each run's position error against the cycle
// (log scale, 1 mm to 3 m), with the "correct" threshold, so that convergence, its spread over
// seeds and any lost track show at a glance. Written atomically.
void draw_localization_errors(const std::filesystem::path& png,
                              const std::vector<std::vector<double>>& errors_per_run,
                              double correct_xy);

// The err_xy column of a run's cycles.csv; empty when the run has none.
std::vector<double> read_position_errors(const std::filesystem::path& cycles_csv);

}  // namespace hycar::experiment
