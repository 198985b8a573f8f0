#include "hycar/controller/hycar_options.h"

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
           "cycle before, so a run's outputs depend only on its seed",
           {"lockstep"}},
          {"threaded",
           &O::threaded,
           "",
           {},
           "each module (localizer, vital, functional, deliberative) in its own thread; false: "
           "one after the other on the host's thread, with identical outputs"},
          {"functional_period", &O::functional_period, "cycles", Range::between(1, 1000),
           "cycles between steps of the functional layer"},
          {"deliberative_period", &O::deliberative_period, "cycles", Range::between(1, 1000),
           "cycles between the deliberative layer's looks at the re-plan request"},
      }};
  return s;
}

}  // namespace hycar::controller
