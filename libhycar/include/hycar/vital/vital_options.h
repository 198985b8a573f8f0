#pragma once

#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/config/section_schema.h"
#include "hycar/vital/arbitrator.h"
#include "hycar/vital/avoid_obstacles_behaviour.h"
#include "hycar/vital/behaviour.h"
#include "hycar/vital/go_back_behaviour.h"
#include "hycar/vital/move_to_target_behaviour.h"
#include "hycar/vital/stop_behaviour.h"
#include "hycar/vital/wander_behaviour.h"

namespace hycar::vital {

// [vital]: the elementary behaviours' knobs, their priority and the arbitrator's fusion rule.
struct VitalOptions {
  // As the file spells it; `priority` below is what the layer uses.
  std::vector<std::string> priority_names = {"stop", "go_back", "avoid_obstacles", "move_to_target",
                                             "wander"};
  FusionRule fusion = FusionRule::Priority;
  double stop_safety_distance = StopBehaviour::Options{}.safety_distance;
  double stop_sector_deg = 34.4;
  double stop_sweep_s = StopBehaviour::Options{}.sweep_horizon;
  double stop_sweep_margin = StopBehaviour::Options{}.sweep_margin;
  double target_speed = MoveToTargetBehaviour::Options{}.cruise_speed;
  double target_slow_distance = MoveToTargetBehaviour::Options{}.slow_distance;
  double wander_speed = WanderBehaviour::Options{}.cruise_speed;
  int wander_change_cycles = WanderBehaviour::Options{}.change_cycles;
  int go_back_stall_cycles = GoBackBehaviour::Options{}.stall_cycles;
  int go_back_cycles = GoBackBehaviour::Options{}.back_cycles;
  double go_back_speed = GoBackBehaviour::Options{}.back_speed;
  double avoid_speed = AvoidObstaclesBehaviour::Options{}.cruise_speed;
  double avoid_engage_distance = AvoidObstaclesBehaviour::Options{}.engage_distance;
  double avoid_release_distance = AvoidObstaclesBehaviour::Options{}.release_distance;
  double avoid_repulsion_scale = AvoidObstaclesBehaviour::Options{}.repulsion_scale;
  double avoid_time_constant = AvoidObstaclesBehaviour::Options{}.direction_time_constant;
  double avoid_dead_band = AvoidObstaclesBehaviour::Options{}.dead_band;
  double shunt_leg = MoveToTargetBehaviour::Options{}.shunt_leg;

  // The behaviours the layer runs, highest priority first; one the list leaves out never acts.
  std::vector<BehaviourKind> priority;

  // The section read, with the behaviour names turned into kinds once: an unknown or repeated
  // name is an InputError naming [vital] priority and the nearest behaviour.
  static VitalOptions load(const config::ConfigFile& file);
  static const config::SectionSchema<VitalOptions>& schema();
};

const char* to_string(BehaviourKind kind);

// The behaviour of one kind for `robot`, with its options from [vital]. The wander behaviour
// draws from `seed`; the others have no randomness.
std::unique_ptr<Behaviour> make_behaviour(BehaviourKind kind, const VitalOptions& options,
                                          const RobotModel& robot, std::uint64_t seed);

}  // namespace hycar::vital
