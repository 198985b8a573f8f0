#pragma once

#include "hycar/core/sensor_frame.h"

namespace hycar::controller {

// One of the controller's concurrent parts (the localizer, and each layer). A module reads the
// blackboard's committed snapshots and the cycle's frame, and publishes only to the slots whose
// writer it claimed when it was built; it shares nothing else, so that each can run in its own
// thread.
class Module {
 public:
  virtual ~Module() = default;
  virtual const char* name() const = 0;
  virtual void step(const SensorFrame& frame) = 0;
};

}  // namespace hycar::controller
