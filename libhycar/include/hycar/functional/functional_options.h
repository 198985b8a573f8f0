#pragma once

#include <string>
#include <vector>

#include "hycar/config/section_schema.h"
#include "hycar/functional/map_updater.h"
#include "hycar/functional/plan_monitor.h"
#include "hycar/functional/sequencer.h"

namespace hycar::functional {

enum class MissionInit { Known, Global };

// How a batch's runs share the goals. tour: every run visits them all, in order. one_per_run: run
// i of a batch goes to goal i mod N alone, so that N goals times k seeds is one batch of N k
// runs (the paper's navigation experiment, ten destinations from one start).
enum class MissionOrder { Tour, OnePerRun };

// [mission]: where the robot is sent, in order.
struct MissionOptions {
  std::vector<std::string> goals;  // "X Y" or a room label each
  double goal_tolerance = PlanMonitorOptions{}.goal_tolerance;
  double goal_timeout_s = SequencerOptions{}.goal_timeout_s;
  // known: the localizer starts at [localizer] init_pose with its spread; global: lost.
  MissionInit init = MissionInit::Known;
  MissionOrder order = MissionOrder::Tour;

  // The mission of run `index` of a batch: itself for a tour, goal index mod N alone (as a tour
  // of one) for one_per_run.
  MissionOptions for_run(int index) const;

  static const config::SectionSchema<MissionOptions>& schema();
};

// [functional]: the sequencer's and the plan monitor's knobs.
struct FunctionalOptions {
  int localized_cycles = SequencerOptions{}.localized_cycles;
  int lost_cycles = SequencerOptions{}.lost_cycles;
  double recover_s = SequencerOptions{}.recover_s;
  int max_replans = SequencerOptions{}.max_replans;
  double replan_progress_m = SequencerOptions{}.replan_progress_m;
  double lookahead = PlanMonitorOptions{}.lookahead;
  double blocked_ahead = PlanMonitorOptions{}.blocked_ahead;
  double blocked_persist_s = PlanMonitorOptions{}.blocked_persist_s;
  double stall_s = PlanMonitorOptions{}.stall_s;
  double progress_m = PlanMonitorOptions{}.progress_m;
  double overlay_decay_per_second = MapUpdater::Options{}.decay_per_second;
  double overlay_held_decay_per_second = MapUpdater::Options{}.held_decay_per_second;
  double overlay_max_range = MapUpdater::Options{}.max_range_used;

  // The sequencer's options, a goal's own time measured at `cruise` (m/s) over `cycle_time` (s)
  // cycles.
  SequencerOptions sequencer(const MissionOptions& mission, double cycle_time, double cruise) const;
  MapUpdater::Options map_updater() const;
  PlanMonitorOptions monitor(const MissionOptions& mission) const;

  static const config::SectionSchema<FunctionalOptions>& schema();
};

}  // namespace hycar::functional
