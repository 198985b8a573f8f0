#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>

#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"
#include "support/read_file.h"

namespace hycar::test {

// Runs the scenario file `scenario` with `seed` into the run directory `out`, as `hycar run`
// does, and reads back the run's metrics.json.
inline nlohmann::json run_metrics(const std::filesystem::path& scenario,
                                  const std::filesystem::path& out, std::uint64_t seed) {
  experiment::run_scenario(experiment::ExperimentScenario::load(scenario), seed, out);
  return nlohmann::json::parse(read_file(out / "metrics.json"));
}

}  // namespace hycar::test
