#include "hycar/controller/hycar_options.h"

#include <string>

namespace hycar::controller {

using config::Range;

const config::SectionSchema<HycarOptions>& HycarOptions::schema() {
  using O = HycarOptions;
  static const config::SectionSchema<O> s{
      "hycar",
      "The HyCAR controller: how its modules are threaded and clocked",
      {
          {"timing",
           config::enum_member<&O::timing>(),
           "",
           {},
           "lockstep: each module steps once per cycle (or per period) on the snapshots of the "
           "cycle before, so a run's outputs depend only on its seed; realtime: each module runs "
           "free in its own thread at its own rate (the ..._rate_hz keys) on the newest frame and "
           "sees the others' publications at once (a real robot, or a run with [run] pace = "
           "realtime); its runs are not reproducible",
           {"lockstep", "realtime"}},
          {"threaded",
           &O::threaded,
           "",
           {},
           "each module (localizer, vital, functional, deliberative) in its own thread; false: "
           "one after the other on the host's thread, with identical outputs (lockstep only)"},
          {"functional_period", &O::functional_period, "cycles", Range::between(1, 1000),
           "lockstep: cycles between steps of the functional layer"},
          {"deliberative_period", &O::deliberative_period, "cycles", Range::between(1, 1000),
           "lockstep: cycles between the deliberative layer's looks at the re-plan request"},
          {"localizer_rate_hz", &O::localizer_rate_hz, "Hz", Range::between(0.1, 1000),
           "realtime: the localizer's updates per second, at most one per frame"},
          {"vital_rate_hz", &O::vital_rate_hz, "Hz", Range::between(0.1, 1000),
           "realtime: the vital layer's commands per second, at most one per frame"},
          {"functional_rate_hz", &O::functional_rate_hz, "Hz", Range::between(0.1, 1000),
           "realtime: the functional layer's steps per second, at most one per frame"},
          {"deliberative_rate_hz", &O::deliberative_rate_hz, "Hz", Range::between(0.1, 1000),
           "realtime: the deliberative layer's looks at the re-plan request per second"},
      }};
  return s;
}

void HycarOptions::check(const config::ConfigFile& file) const {
  const HycarOptions defaults;
  const bool realtime = timing == Timing::Realtime;
  if (realtime && !threaded)
    file.fail("hycar", "threaded", "timing = realtime runs each module in its own thread");
  // A key the timing ignores may repeat its default (an effective-config dump lists every key),
  // but a value of its own would be silently lost.
  const auto unused = [&](bool differs, const char* key, const char* instead) {
    if (differs)
      file.fail("hycar", key,
                std::string("has no effect with timing = ") + (realtime ? "realtime" : "lockstep") +
                    "; use " + instead);
  };
  if (realtime) {
    unused(functional_period != defaults.functional_period, "functional_period",
           "functional_rate_hz");
    unused(deliberative_period != defaults.deliberative_period, "deliberative_period",
           "deliberative_rate_hz");
  } else {
    unused(localizer_rate_hz != defaults.localizer_rate_hz, "localizer_rate_hz",
           "timing = realtime");
    unused(vital_rate_hz != defaults.vital_rate_hz, "vital_rate_hz", "timing = realtime");
    unused(functional_rate_hz != defaults.functional_rate_hz, "functional_rate_hz",
           "functional_period");
    unused(deliberative_rate_hz != defaults.deliberative_rate_hz, "deliberative_rate_hz",
           "deliberative_period");
  }
}

}  // namespace hycar::controller
