#include "hycar/functional/functional_options.h"

namespace hycar::functional {

using config::Range;

const config::SectionSchema<MissionOptions>& MissionOptions::schema() {
  using O = MissionOptions;
  static const config::SectionSchema<O> s{
      "mission",
      "The HyCAR controller's mission: goals visited in order",
      {
          {"goals", &O::goals, "", {}, "goals in order: X Y in m, or a room label, each"},
          {"goal_tolerance", &O::goal_tolerance, "m", Range::above(0),
           "a goal is reached when the estimate is this close to it"},
          {"goal_timeout_s", &O::goal_timeout_s, "s", Range::at_least(0),
           "a goal not reached within this time is given up; 0: the goal's own time, 3000 "
           "cycles plus four times its first plan's length at [vital] target_speed (3000 "
           "cycles alone until a plan is found)"},
          {"init",
           config::enum_member<&O::init>(),
           "",
           {},
           "known: the localizer starts at [localizer] init_pose (the robot's start pose when "
           "that is empty) with its spread; global: it starts lost and the robot wanders until "
           "it is localized",
           {"known", "global"}},
          {"order",
           config::enum_member<&O::order>(),
           "",
           {},
           "tour: each run visits every goal in order; one_per_run: run i of a batch (hycar run "
           "--run i) goes to goal i mod N alone",
           {"tour", "one_per_run"}},
      }};
  return s;
}

MissionOptions MissionOptions::for_run(int index) const {
  if (order == MissionOrder::Tour || goals.empty())
    return *this;
  MissionOptions one = *this;
  one.goals = {goals[static_cast<std::size_t>(index) % goals.size()]};
  one.order = MissionOrder::Tour;
  return one;
}

SequencerOptions FunctionalOptions::sequencer(const MissionOptions& mission, double cycle_time,
                                              double cruise) const {
  return {.localized_cycles = localized_cycles,
          .lost_cycles = lost_cycles,
          .recover_s = recover_s,
          .max_replans = max_replans,
          .replan_progress_m = replan_progress_m,
          .goal_timeout_s = mission.goal_timeout_s,
          .cycle_time = cycle_time,
          .cruise = cruise};
}

MapUpdater::Options FunctionalOptions::map_updater() const {
  MapUpdater::Options o;
  o.decay_per_second = overlay_decay_per_second;
  o.held_decay_per_second = overlay_held_decay_per_second;
  o.max_range_used = overlay_max_range;
  return o;
}

PlanMonitorOptions FunctionalOptions::monitor(const MissionOptions& mission) const {
  return {.lookahead = lookahead,
          .goal_tolerance = mission.goal_tolerance,
          .blocked_ahead = blocked_ahead,
          .blocked_persist_s = blocked_persist_s,
          .stall_s = stall_s,
          .progress_m = progress_m};
}

const config::SectionSchema<FunctionalOptions>& FunctionalOptions::schema() {
  using O = FunctionalOptions;
  static const config::SectionSchema<O> s{
      "functional",
      "Functional layer (paper §2.1.4): the sequencer and the plan monitor",
      {
          {"localized_cycles", &O::localized_cycles, "", Range::at_least(1),
           "consecutive localized updates before the robot plans"},
          {"lost_cycles", &O::lost_cycles, "", Range::at_least(1),
           "consecutive not-localized updates that send the robot back to wandering"},
          {"recover_s", &O::recover_s, "s", Range::at_least(0),
           "time spent wandering clear after a stall, before planning again"},
          {"max_replans", &O::max_replans, "", Range::at_least(0),
           "re-plans in a row without progress before the goal is given up"},
          {"replan_progress_m", &O::replan_progress_m, "m", Range::above(0),
           "a plan followed this much nearer the goal clears the re-plan count"},
          {"lookahead", &O::lookahead, "m", Range::above(0),
           "the near target handed to the vital layer lies this far ahead along the plan"},
          {"blocked_ahead", &O::blocked_ahead, "m", Range::above(0),
           "length of plan ahead checked against the obstacle overlay"},
          {"blocked_persist_s", &O::blocked_persist_s, "s", Range::at_least(0),
           "the overlay must block the plan ahead this long before a re-plan is asked for"},
          {"stall_s", &O::stall_s, "s", Range::above(0),
           "no progress along the plan for this long is a stall"},
          {"progress_m", &O::progress_m, "m", Range::above(0), "what counts as progress"},
          {"overlay_decay_per_second", &O::overlay_decay_per_second, "log-odds/s",
           Range::at_least(0),
           "map updater: how fast evidence fades, so that a moving obstacle leaves no ghost"},
          {"overlay_held_decay_per_second", &O::overlay_held_decay_per_second, "log-odds/s",
           Range::at_least(0),
           "map updater: how fast the obstacles that blocked the path fade, so that the "
           "re-plan's detour does not forget them"},
          {"overlay_max_range", &O::overlay_max_range, "m", Range::above(0),
           "map updater: readings count up to this range"},
      }};
  return s;
}

}  // namespace hycar::functional
