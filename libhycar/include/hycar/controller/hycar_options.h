#pragma once

#include "hycar/config/config_file.h"
#include "hycar/config/section_schema.h"

namespace hycar::controller {

// How the controller's modules are clocked.
enum class Timing {
  // Every module steps on the frame's cycle, on what the others published the cycle before, so
  // a run is the same whatever the scheduling.
  Lockstep,
  // Every module runs free in its own thread at its own rate, on the newest frame, and sees what
  // the others publish at once: for a real robot or a live run. Runs are not reproducible.
  Realtime,
};

// [hycar]: the controller's threads and clock.
struct HycarOptions {
  Timing timing = Timing::Lockstep;
  // Each module in its own thread (the paper's architecture); false steps them one after the
  // other on the host's thread, with the same outputs, for debugging and profiling.
  bool threaded = true;
  int functional_period = 1;    // lock-step: cycles between steps of the functional layer
  int deliberative_period = 1;  // lock-step: cycles between looks at the re-plan request
  // Real time: each module's steps per second (at most one per frame the host delivers).
  double localizer_rate_hz = 10;
  double vital_rate_hz = 20;
  double functional_rate_hz = 10;
  double deliberative_rate_hz = 5;

  static const config::SectionSchema<HycarOptions>& schema();
  // Refuses a combination the timing cannot honour (real time on one thread), or a key of the
  // other timing set away from its default, naming [hycar] and the key. Throws InputError.
  void check(const config::ConfigFile& file) const;
};

}  // namespace hycar::controller
