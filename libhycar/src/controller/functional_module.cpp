#include "hycar/controller/functional_module.h"

#include <utility>

#include "hycar/deliberative/planning_map.h"

namespace hycar::controller {

using functional::SequencerState;

FunctionalModule::FunctionalModule(const functional::FunctionalOptions& options,
                                   const functional::MissionOptions& mission,
                                   std::vector<mrpt::math::TPoint2D> goals, const RobotModel& robot,
                                   double cruise,
                                   std::shared_ptr<const deliberative::PlanningMap> map,
                                   Board& board)
    : goals_(std::move(goals)),
      robot_(robot),
      map_(map),
      updater_(map_->grid(), options.map_updater()),
      sequencer_(options.sequencer(mission, robot.cycle_time, cruise),
                 static_cast<int>(goals_.size()), mission.init == functional::MissionInit::Known),
      monitor_(options.monitor(mission), std::move(map)),
      board_(board),
      sequencer_out_(board.sequencer.claim_writer()),
      request_out_(board.plan_request.claim_writer()),
      overlay_out_(board.overlay.claim_writer()) {}

void FunctionalModule::update_overlay(const blackboard::Snapshot<LocalizerSlot>& localizer,
                                      double time, std::uint64_t cycle) {
  if (!localizer || localizer.version == overlay_from_)
    return;
  overlay_from_ = localizer.version;
  const auto& state = localizer->state;
  // The overlay was drawn from the pose the localizer has now given up: where that pose was
  // wrong, its "obstacles" are the map's own walls seen from elsewhere, held across a doorway
  // the robot then never got through (lost.ini).
  relocalized_ = state.relocalizations != relocalizations_;
  relocalizations_ = state.relocalizations;
  if (relocalized_)
    updater_.forget();
  // The localizer numbers its mounts as the robot's; a filtered reading names its mount.
  std::vector<bool> unmapped(robot_.mounts.size(), false);
  for (const auto& f : state.filtered) {
    if (f.sensor_id >= 0 && static_cast<std::size_t>(f.sensor_id) < unmapped.size())
      unmapped[static_cast<std::size_t>(f.sensor_id)] = true;
  }
  functional::MapUpdateInput in;
  in.time = time;
  in.pose = state.estimate.pose;
  for (const RangeReading& r : localizer->readings) {
    for (std::size_t m = 0; m < robot_.mounts.size(); ++m) {
      const SensorMount& mount = robot_.mounts[m];
      if (mount.sensor == r.sensor && mount.beam == r.beam) {
        in.readings.push_back({mount, r.range, unmapped[m]});
        break;
      }
    }
  }
  // Evidence is only taken while localized: readings placed from a wrong pose would draw
  // obstacles where there are none.
  if (!state.localized)
    in.readings.clear();
  updater_.update(in);
  if (updater_.overlay().version() != overlay_version_ || cycle == 0) {
    overlay_version_ = updater_.overlay().version();
    overlay_out_.publish({updater_.snapshot()}, cycle);
  }
}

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
  update_overlay(localizer, frame.time, frame.cycle);
  // Its own overlay, as it stands after this update: the monitor need not wait a cycle for it.
  const auto overlay = updater_.snapshot();
  const mrpt::math::TPose2D pose =
      localizer ? localizer->state.estimate.pose : mrpt::math::TPose2D{};

  functional::SequencerInputs in;
  in.time = frame.time;
  in.localized = localizer && localizer->state.localized;
  in.relocalized = std::exchange(relocalized_, false);
  in.plan_ready = adopt_plan(plan ? plan.value.get() : nullptr, frame.time, in.plan_found);
  functional::PlanReport report;
  if (sequencer_.outputs().state == SequencerState::Following || in.plan_ready) {
    report = monitor_.update(pose, overlay.get(), frame.time);
    in.goal_reached = report.goal_reached;
    in.path_blocked = report.blocked;
    in.stalled = report.stalled;
    in.remaining_m = report.remaining_m;
    // What blocked the way, or what the robot stalled in front of, is what the re-plan goes
    // round: remembered longer than the rest. Not holding at a stall, the robot forgot a shut
    // doorway on its detour and came back to it (modified.ini).
    if (report.blocked || report.stalled)
      updater_.hold_obstacles();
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
