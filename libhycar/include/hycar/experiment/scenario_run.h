#pragma once

#include <cstdint>
#include <filesystem>

#include "hycar/experiment/experiment_scenario.h"
#include "simrob3d/simulation.h"

namespace hycar::experiment {

// What a run writes beyond its usual record, asked for from outside the scenario so that its
// config.ini and every other file stay the same.
struct ExtraOutputs {
  bool rawlog = false;  // run.rawlog and run_groundtruth.txt, as [run] rawlog = true
  // run.mp4, as [run] video = true or 3d; Off: as the scenario says
  simrob3d::VideoMode video = simrob3d::VideoMode::Off;
  // a live window on the run (hycar run --view); config.ini gains the obstacle moves made in it
  simrob3d::FrameSinkFactory live = {};
};

// One run of a scenario as `hycar run` makes it: the simulation, with the localizer riding along
// and scored against ground truth when [localizer] enabled is set.
simrob3d::Simulation::Metrics run_scenario(const ExperimentScenario& scenario, std::uint64_t seed,
                                           const std::filesystem::path& run_dir,
                                           hycar::Progress* progress = nullptr,
                                           const ExtraOutputs& extra = {});

}  // namespace hycar::experiment
