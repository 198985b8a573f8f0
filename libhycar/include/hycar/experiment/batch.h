#pragma once

#include <filesystem>
#include <ostream>

#include "hycar/experiment/experiment_scenario.h"

namespace hycar::experiment {

struct BatchOutcome {
  int completed = 0;  // run now, successfully
  int skipped = 0;    // finished by an earlier batch
  int failed = 0;
};

// `runs` runs of a scenario with seeds base, base+1, ..., `jobs` at a time, each in
// out/run-NNN/. A run whose directory already holds metrics.json is not run again; a failing
// run is reported on `log` and the others go on. Ends with out/summary.json and summary.csv:
// mean and standard deviation of every metric over the finished runs, and for localization
// runs REPORT.md, the batch as a row of the paper's Table 1, and localization.png, every run's
// position error over the cycles.
BatchOutcome run_batch(const ExperimentScenario& scenario, std::uint64_t base_seed, int runs,
                       int jobs, const std::filesystem::path& out, std::ostream& log);

}  // namespace hycar::experiment
