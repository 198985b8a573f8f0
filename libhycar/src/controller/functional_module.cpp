#include "hycar/controller/functional_module.h"

#include "hycar/deliberative/planning_map.h"

namespace hycar::controller {

using functional::SequencerState;

FunctionalModule::FunctionalModule(const functional::FunctionalOptions& options,
                                   const functional::MissionOptions& mission,
                                   std::vector<mrpt::math::TPoint2D> goals,
                                   std::shared_ptr<const deliberative::PlanningMap> map,
                                   Board& board)
    : goals_(std::move(goals)),
      sequencer_(options.sequencer(mission), static_cast<int>(goals_.size()),
                 mission.init == functional::MissionInit::Known),
      monitor_(options.monitor(mission), std::move(map)),
      board_(board),
      sequencer_out_(board.sequencer.claim_writer()),
      request_out_(board.plan_request.claim_writer()) {}

bool FunctionalModule::adopt_plan(const PlanSlot* plan, double time, bool& found) {
  if (plan == nullptr || requested_ == 0 || plan->request_id != requested_ ||
      adopted_ == requested_)
    return false;
  adopted_ = requested_;
  found = plan->path.found;
  if (found)
    monitor_.follow(plan->path.waypoints, time);
  return true;
}

void FunctionalModule::request_plan(const mrpt::math::TPose2D& pose, std::uint64_t cycle) {
  monitor_.clear();
  const int goal = sequencer_.outputs().goal;
  PlanRequestSlot request;
  request.id = ++requested_;
  request.start = {pose.x, pose.y};
  request.goal = goals_[static_cast<std::size_t>(goal)];
  request.goal_index = goal;
  request_out_.publish(request, cycle);
}

void FunctionalModule::step(const SensorFrame& frame) {
  const auto localizer = board_.localizer.read();
  const auto plan = board_.plan.read();
  const auto overlay = board_.overlay.read();
  const mrpt::math::TPose2D pose =
      localizer ? localizer->state.estimate.pose : mrpt::math::TPose2D{};

  functional::SequencerInputs in;
  in.time = frame.time;
  in.localized = localizer && localizer->state.localized;
  in.plan_ready = adopt_plan(plan ? plan.value.get() : nullptr, frame.time, in.plan_found);
  functional::PlanReport report;
  if (sequencer_.outputs().state == SequencerState::Following || in.plan_ready) {
    report = monitor_.update(pose, overlay ? overlay->overlay.get() : nullptr, frame.time);
    in.goal_reached = report.goal_reached;
    in.path_blocked = report.blocked;
    in.stalled = report.stalled;
  }
  const functional::SequencerOutputs& out = sequencer_.step(in);
  // A plan starts from the estimate, so it waits for the localizer's first word.
  want_plan_ = want_plan_ || out.request_plan;
  if (want_plan_ && localizer) {
    request_plan(pose, frame.cycle);
    want_plan_ = false;
  }

  SequencerSlot slot;
  slot.sequencer = out;
  slot.active = functional::Sequencer::active_behaviours(out.state);
  if (out.state == SequencerState::Following) {
    slot.target = report.target;
    slot.waypoint = report.waypoint;
    slot.remaining_m = report.remaining_m;
    slot.plan_id = adopted_;
  }
  sequencer_out_.publish(std::move(slot), frame.cycle);
}

}  // namespace hycar::controller
