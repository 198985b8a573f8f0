#include "hycar/controller/scheduler.h"

#include <stdexcept>

#include "hycar/controller/lockstep_scheduler.h"
#include "hycar/controller/realtime_scheduler.h"

namespace hycar::controller {

blackboard::Visibility Scheduler::visibility(Timing timing) {
  switch (timing) {
    case Timing::Lockstep:
      return blackboard::Visibility::AtCommit;
    case Timing::Realtime:
      return blackboard::Visibility::Immediate;
  }
  throw std::logic_error("scheduler: unhandled timing");
}

std::unique_ptr<Scheduler> Scheduler::create(const HycarOptions& options,
                                             const ControllerModules& modules,
                                             std::function<void()> commit) {
  switch (options.timing) {
    case Timing::Lockstep:
      return std::make_unique<LockstepScheduler>(
          std::vector<LockstepScheduler::Entry>{
              {modules.localizer, 1},
              {modules.vital, 1},
              {modules.functional, options.functional_period},
              {modules.deliberative, options.deliberative_period}},
          std::move(commit), options.threaded);
    case Timing::Realtime:
      return std::make_unique<RealtimeScheduler>(std::vector<RealtimeScheduler::Entry>{
          {modules.localizer, options.localizer_rate_hz},
          {modules.vital, options.vital_rate_hz},
          {modules.functional, options.functional_rate_hz},
          {modules.deliberative, options.deliberative_rate_hz}});
  }
  throw std::logic_error("scheduler: unhandled timing");
}

}  // namespace hycar::controller
