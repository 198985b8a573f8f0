#pragma once

#include "hycar/config/section_schema.h"

namespace hycar::controller {

// How the controller's modules are clocked. Lock-step: every module steps on the frame's cycle,
// on what the others published the cycle before, so a run is the same whatever the scheduling.
enum class Timing { Lockstep };

// [hycar]: the controller's threads and clock.
struct HycarOptions {
  Timing timing = Timing::Lockstep;
  // Each module in its own thread (the paper's architecture); false steps them one after the
  // other on the host's thread, with the same outputs, for debugging and profiling.
  bool threaded = true;
  int functional_period = 1;    // cycles between steps of the functional layer
  int deliberative_period = 1;  // cycles between looks at the re-plan request

  static const config::SectionSchema<HycarOptions>& schema();
};

}  // namespace hycar::controller
