#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "hycar/core/module_seed.h"
#include "simrob3d/controller.h"
#include "simrob3d/cycle_observer.h"
#include "simrob3d/frame_sink.h"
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
  const std::string& telemetry_header;  // the controller's own columns, once it has started
};
using ObserverFactory =
    std::function<std::vector<std::unique_ptr<CycleObserver>>(const RunContext& context)>;

// What a front end adds to a run without the simulator knowing what it is.
struct RunHooks {
  ObserverFactory observers;
  // Writes the run's config.ini; by default the scenario's own dump.
  std::function<void(std::ostream&)> write_config;
  // Makes the controller of [controller] type = hycar, which the host program builds in.
  std::function<std::unique_ptr<Controller>()> builtin_controller;
  // Record the run as an MRPT rawlog as [run] rawlog = true does, without changing the
  // scenario (so config.ini stays the same): `hycar run --rawlog`, or one run of a batch.
  bool rawlog = false;
  // Write run.mp4 as [run] video does, likewise without changing the scenario; Off leaves it
  // to the scenario.
  VideoMode video = VideoMode::Off;
  // A live window on the run (hycar run --view): shown every frame it asks for, and the obstacle
  // moves made in it are scheduled and written into config.ini.
  FrameSinkFactory live;
};

// Observers draw their generators from module_seed(seed, kFirstObserverModule + k): the ids
// below it belong to the simulator's own modules.
inline constexpr std::uint64_t kFirstObserverModule = 5;

// One run of a scenario with one seed: builds the maps, the world, the robot and its controller,
// runs the cycles, and writes the run directory (config.ini, seed, cycles.csv, metrics.json,
// trajectory_true.tum, trajectory_odom.tum, figure.png, run.rawlog and run_groundtruth.txt when
// asked for, run.mp4 with [run] video, and what the observers add) all at once.
// The same scenario and seed give byte-identical files, whatever else runs at the same time.
class Simulation {
 public:
  using Metrics = std::map<std::string, double>;

  static Metrics run(const Scenario& scenario, std::uint64_t seed,
                     const std::filesystem::path& run_dir, hycar::Progress* progress = nullptr,
                     const RunHooks& hooks = {});
};

using hycar::module_seed;

}  // namespace simrob3d
