#include "hycar/experiment/scenario_run.h"

#include "hycar/core/progress.h"
#include "hycar/experiment/localization_observer.h"
#include "hycar/maps/environment.h"

namespace hycar::experiment {

simrob3d::Simulation::Metrics run_scenario(const ExperimentScenario& sc, std::uint64_t seed,
                                           const std::filesystem::path& run_dir,
                                           hycar::Progress* progress) {
  const auto observers = [&sc](const simrob3d::RunContext& run) {
    std::vector<std::unique_ptr<simrob3d::CycleObserver>> observers;
    if (!sc.localizer.enabled)
      return observers;
    // Its tables can take tens of seconds on a large map, before the first cycle.
    if (run.progress)
      run.progress->advance(0, "expected-range tables");
    observers.push_back(std::make_unique<LocalizationObserver>(
        sc, run.map.grid, run.sensors,
        simrob3d::module_seed(run.seed, simrob3d::kFirstObserverModule)));
    if (run.progress)
      run.progress->advance(0, "simulating");
    return observers;
  };
  return simrob3d::Simulation::run(sc.sim, seed, run_dir, progress, observers,
                                   [&sc](std::ostream& out) { sc.write(out); });
}

}  // namespace hycar::experiment
