#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hycar/controller/board.h"
#include "hycar/controller/controller_config.h"
#include "hycar/controller/controller_drawing.h"
#include "hycar/core/command.h"
#include "hycar/core/robot_model.h"
#include "hycar/core/sensor_frame.h"

namespace hycar::maps {
struct Environment;
}
namespace hycar::deliberative {
class PlanningMap;
}

namespace hycar::controller {

class LocalizerModule;
class VitalModule;
class FunctionalModule;
class DeliberativeModule;
class Scheduler;

// The HyCAR controller (paper §2, Fig. 1): the localizer and the vital, functional and
// deliberative layers, each a module in its own thread, talking only through the blackboard.
// It sees what a robot's controller sees (the robot's description, its configuration, one sensor
// frame per cycle) and answers with one command: never ground truth, never the simulator.
// [hycar] timing picks the clock: lock-step (step waits for the cycle's steps; reproducible) or
// real time (step hands the frame over and returns the newest command at once; not
// reproducible).
class HycarController {
 public:
  // Builds the map's views, the localizer's tables, the planner and the layers, and resolves the
  // mission's goals. Throws InputError for what the map refutes (a goal in a wall, an unknown
  // room), naming [mission] goals. `drawn`: the host will ask for drawing(); otherwise the
  // localizer publishes no particles, which would cost a subsample every cycle for nothing.
  HycarController(const RobotModel& robot, HycarConfig config, std::uint64_t seed,
                  bool drawn = false);
  ~HycarController();
  HycarController(const HycarController&) = delete;
  HycarController& operator=(const HycarController&) = delete;

  // The command for `frame`: lock-step, the one the vital layer made from it; real time, the
  // newest one (a stop before the vital layer's first step). Rethrows a module's failure.
  Command step(const SensorFrame& frame);

  // What the controller reports of itself each cycle, for the host's records: column names, and
  // the last step's cells, both comma-separated.
  static std::string telemetry_header();
  std::string telemetry() const;
  // The last step's blackboard publications, one line each: cycle,slot,version,content.
  const std::string& trace() const { return trace_; }
  // Whether the mission is over: every goal reached or given up, as the sequencer last published.
  bool finished() const;
  // What it shows of itself in a picture of the last step: the localizer's particle subsample
  // (when built `drawn`), and the readings of the last step's frame that its distance filter left
  // out, as the frame numbers them.
  ControllerDrawing drawing() const;

  // Wall time spent in each module's steps so far (localizer, vital, functional, deliberative),
  // s: for profiling, never part of a run's outputs.
  std::vector<std::pair<std::string, double>> module_seconds() const;

 private:
  void record_trace(std::uint64_t cycle);

  HycarConfig config_;
  std::vector<SensorMount> mounts_;  // a filtered reading's sensor id indexes these
  std::uint64_t last_cycle_ = 0;     // the last step's frame
  std::shared_ptr<const maps::Environment> env_;
  std::shared_ptr<const deliberative::PlanningMap> map_;
  Board board_;
  std::unique_ptr<LocalizerModule> localizer_;
  std::unique_ptr<VitalModule> vital_;
  std::unique_ptr<FunctionalModule> functional_;
  std::unique_ptr<DeliberativeModule> deliberative_;
  std::unique_ptr<Scheduler> scheduler_;
  std::uint64_t seen_[7] = {};  // each slot's version already traced
  std::shared_ptr<const deliberative::ObstacleOverlay> traced_overlay_;  // the last one traced
  std::string trace_;
};

}  // namespace hycar::controller
