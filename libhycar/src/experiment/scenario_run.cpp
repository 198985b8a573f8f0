#include "hycar/experiment/scenario_run.h"

#include "hycar/core/progress.h"
#include "hycar/experiment/builtin_hycar.h"
#include "hycar/experiment/localization_observer.h"
#include "hycar/experiment/navigation_observer.h"
#include "hycar/maps/environment.h"

namespace hycar::experiment {

namespace {

// What rides along a run: the HyCAR controller carries its own localizer, scored from its
// telemetry; under any other controller the localizer rides beside it, fed the same frames.
std::vector<std::unique_ptr<simrob3d::CycleObserver>> localizer_observers(
    const ExperimentScenario& sc, const simrob3d::RunContext& run) {
  std::vector<std::unique_ptr<simrob3d::CycleObserver>> observers;
  if (sc.hycar) {
    observers.push_back(std::make_unique<NavigationObserver>(
        run.telemetry_header, static_cast<int>(sc.hycar->mission.goals.size()), sc.scoring()));
    return observers;
  }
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
}

// What rides along a run: the HyCAR controller carries its own localizer, scored from its
// telemetry; under any other controller the localizer rides beside it, fed the same frames.
// The expectation comes last, to judge the metrics the others add.
simrob3d::ObserverFactory observers_for(const ExperimentScenario& sc) {
  return [&sc](const simrob3d::RunContext& run) {
    auto observers = localizer_observers(sc, run);
    if (sc.expect)
      observers.push_back(std::make_unique<ExpectationObserver>(*sc.expect));
    return observers;
  };
}

}  // namespace

simrob3d::Simulation::Metrics run_scenario(const ExperimentScenario& sc, std::uint64_t seed,
                                           const std::filesystem::path& run_dir,
                                           hycar::Progress* progress, const ExtraOutputs& extra) {
  simrob3d::RunHooks hooks;
  hooks.observers = observers_for(sc);
  hooks.write_config = [&sc](std::ostream& out) { sc.write(out); };
  hooks.builtin_controller = [] { return std::make_unique<BuiltinHycarController>(); };
  hooks.rawlog = extra.rawlog;
  hooks.video = extra.video;
  hooks.live = extra.live;
  return simrob3d::Simulation::run(sc.sim, seed, run_dir, progress, hooks);
}

}  // namespace hycar::experiment
