#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "simrob3d/cycle_observer.h"
#include "simrob3d/range_sensor.h"
#include "simrob3d/scenario.h"

namespace hycar {
class Progress;
}
namespace hycar::maps {
struct Environment;
}

namespace simrob3d {

// What a run's observers are made from, once the simulator has set the run up: the map the
// robot is given (never the world), its sensors, the run's seed and the progress bar.
struct RunContext {
  const hycar::maps::Environment& map;
  const std::vector<RangeSensorSpec>& sensors;
  std::uint64_t seed;
  hycar::Progress* progress;
};
using ObserverFactory =
    std::function<std::vector<std::unique_ptr<CycleObserver>>(const RunContext& context)>;

// Observers draw their generators from module_seed(seed, kFirstObserverModule + k): the ids
// below it belong to the simulator's own modules.
inline constexpr std::uint64_t kFirstObserverModule = 5;

// One run of a scenario with one seed: builds the maps, the world, the robot and its controller,
// runs the cycles, and writes the run directory (config.ini, seed, cycles.csv, metrics.json,
// trajectory_true.tum, trajectory_odom.tum, figure.png, and what the observers add) all at once.
// The same scenario and seed give byte-identical files, whatever else runs at the same time.
class Simulation {
 public:
  using Metrics = std::map<std::string, double>;

  // `write_config` writes the run's config.ini; by default the scenario's own dump.
  static Metrics run(const Scenario& scenario, std::uint64_t seed,
                     const std::filesystem::path& run_dir, hycar::Progress* progress = nullptr,
                     const ObserverFactory& observers = {},
                     const std::function<void(std::ostream&)>& write_config = {});
};

// Per-module generators drawn from one run seed, so that adding a draw in one module does not
// shift every other module's numbers.
std::uint64_t module_seed(std::uint64_t run_seed, std::uint64_t module);

}  // namespace simrob3d
