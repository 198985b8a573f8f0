#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "hycar/blackboard/slot.h"
#include "hycar/controller/hycar_options.h"
#include "hycar/controller/module.h"
#include "hycar/core/sensor_frame.h"

namespace hycar::controller {

// The controller's four modules, in the order a scheduler reports them.
struct ControllerModules {
  Module* localizer;
  Module* vital;
  Module* functional;
  Module* deliberative;
};

// What clocks the controller's modules: the host hands it each frame, and it decides when each
// module steps. Chosen once, from [hycar] timing, by `create`.
class Scheduler {
 public:
  virtual ~Scheduler() = default;

  // Takes the host's frame; rethrows a module's failure.
  virtual void run_cycle(const SensorFrame& frame) = 0;
  // Wall time each module has spent in its steps so far, s, in module order: for profiling
  // only, never for anything a run's outputs depend on.
  virtual std::vector<double> busy_seconds() const = 0;

  // When the blackboard's publications must become visible for `timing`.
  static blackboard::Visibility visibility(Timing timing);
  // The scheduler of options.timing over `modules`; `commit` makes a lock-step cycle's
  // publications visible.
  static std::unique_ptr<Scheduler> create(const HycarOptions& options,
                                           const ControllerModules& modules,
                                           std::function<void()> commit);
};

}  // namespace hycar::controller
