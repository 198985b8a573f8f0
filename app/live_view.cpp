#include "live_view.h"

#include <filesystem>

#include "hycar/experiment/experiment_scenario.h"
#include "simrob3d/run_replay.h"

namespace hycar::cli {

void run_in_window(const std::string& title, bool start_paused,
                   const simrob3d::ViewModule::Run& run) {
  simrob3d::view_module({.key = "--view"}).run_in_window(title, start_paused, run);
}

void view_run(const std::string& run_dir, std::optional<double> at) {
  const std::filesystem::path dir(run_dir);
  const auto sc = experiment::ExperimentScenario::load((dir / "config.ini").string());
  simrob3d::RunReplay replay(sc.sim, dir);
  simrob3d::view_module({.key = "hycar view"}).view_replay("hycar view " + run_dir, replay, at);
}

}  // namespace hycar::cli
