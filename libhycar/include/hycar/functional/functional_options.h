#pragma once

#include <string>
#include <vector>

#include "hycar/config/section_schema.h"
#include "hycar/functional/map_updater.h"
#include "hycar/functional/plan_monitor.h"
#include "hycar/functional/sequencer.h"

namespace hycar::functional {

enum class MissionInit { Known, Global };

// [mission]: where the robot is sent, in order.
struct MissionOptions {
  std::vector<std::string> goals;  // "X Y" or a room label each
  double goal_tolerance = PlanMonitorOptions{}.goal_tolerance;
  double goal_timeout_s = SequencerOptions{}.goal_timeout_s;
  // known: the localizer starts at [localizer] init_pose with its spread; global: lost.
  MissionInit init = MissionInit::Known;

  static const config::SectionSchema<MissionOptions>& schema();
};

// [functional]: the sequencer's and the plan monitor's knobs.
struct FunctionalOptions {
  int localized_cycles = SequencerOptions{}.localized_cycles;
  int lost_cycles = SequencerOptions{}.lost_cycles;
  double recover_s = SequencerOptions{}.recover_s;
  int max_replans = SequencerOptions{}.max_replans;
  double lookahead = PlanMonitorOptions{}.lookahead;
  double blocked_ahead = PlanMonitorOptions{}.blocked_ahead;
  double blocked_persist_s = PlanMonitorOptions{}.blocked_persist_s;
  double stall_s = PlanMonitorOptions{}.stall_s;
  double progress_m = PlanMonitorOptions{}.progress_m;
  double overlay_decay_per_second = MapUpdater::Options{}.decay_per_second;
  double overlay_max_range = MapUpdater::Options{}.max_range_used;

  SequencerOptions sequencer(const MissionOptions& mission) const;
  MapUpdater::Options map_updater() const;
  PlanMonitorOptions monitor(const MissionOptions& mission) const;

  static const config::SectionSchema<FunctionalOptions>& schema();
};

}  // namespace hycar::functional
