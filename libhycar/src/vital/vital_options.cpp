#include "hycar/vital/vital_options.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "hycar/config/nearest_name.h"

namespace hycar::vital {

using config::Range;

namespace {

constexpr BehaviourKind kKinds[] = {BehaviourKind::Stop, BehaviourKind::Wander,
                                    BehaviourKind::AvoidObstacles, BehaviourKind::MoveToTarget,
                                    BehaviourKind::GoBack};

std::vector<std::string> kind_names() {
  std::vector<std::string> names;
  for (const BehaviourKind k : kKinds)
    names.emplace_back(to_string(k));
  return names;
}

std::vector<BehaviourKind> kinds_from(const config::ConfigFile& file,
                                      const std::vector<std::string>& names) {
  std::vector<BehaviourKind> kinds;
  const auto all = kind_names();
  for (const std::string& name : names) {
    const auto it = std::find(all.begin(), all.end(), name);
    if (it == all.end()) {
      const std::string near = config::nearest_name(name, all);
      file.fail("vital", "priority",
                "unknown behaviour '" + name + "'" +
                    (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                    "; the behaviours are " + config::detail::format_list(all));
    }
    const BehaviourKind kind = kKinds[it - all.begin()];
    if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end())
      file.fail("vital", "priority", "behaviour '" + name + "' is listed twice");
    kinds.push_back(kind);
  }
  if (std::find(kinds.begin(), kinds.end(), BehaviourKind::Stop) == kinds.end())
    file.fail("vital", "priority",
              "the stop behaviour cannot be left out: it keeps the robot safe");
  return kinds;
}

}  // namespace

const char* to_string(BehaviourKind kind) {
  switch (kind) {
    case BehaviourKind::Stop:
      return "stop";
    case BehaviourKind::Wander:
      return "wander";
    case BehaviourKind::AvoidObstacles:
      return "avoid_obstacles";
    case BehaviourKind::MoveToTarget:
      return "move_to_target";
    case BehaviourKind::GoBack:
      return "go_back";
  }
  return "?";
}

VitalOptions VitalOptions::load(const config::ConfigFile& file) {
  VitalOptions o = schema().load(file);
  o.priority = kinds_from(file, o.priority_names);
  if (o.avoid_release_distance < o.avoid_engage_distance)
    file.fail("vital", "avoid_release_distance",
              "must not be smaller than avoid_engage_distance, or the behaviour would let go "
              "before it took over");
  return o;
}

const config::SectionSchema<VitalOptions>& VitalOptions::schema() {
  using O = VitalOptions;
  static const config::SectionSchema<O> s{
      "vital",
      "Vital layer (paper §2.1.3): elementary behaviours and their arbitration",
      {
          {"priority",
           &O::priority_names,
           "",
           {},
           "the behaviours run, highest priority first (stop, go_back, avoid_obstacles, "
           "move_to_target, wander); the sequencer activates a subset of them per state"},
          {"fusion",
           config::enum_member<&O::fusion>(),
           "",
           {},
           "priority: the first engaged behaviour acts alone; weighted_sum: the engaged "
           "behaviours' commands averaged; a stop always wins",
           {"priority", "weighted_sum"}},
          {"stop_safety_distance", &O::stop_safety_distance, "m", Range::above(0),
           "stop: halt before a reading this close to the footprint in the direction of travel"},
          {"stop_sector_deg", &O::stop_sector_deg, "deg", Range::between(1, 90),
           "stop: half-width of the sector ahead whose readings count"},
          {"stop_sweep_s", &O::stop_sweep_s, "s", Range::at_least(0),
           "stop: a command's arc over this time must not swing the footprint into an echo "
           "within stop_sweep_margin of it (0: the sides are not watched)"},
          {"stop_sweep_margin", &O::stop_sweep_margin, "m", Range::above(0),
           "stop: echoes this close to the footprint narrow a turn that would swing into them"},
          {"target_speed", &O::target_speed, "m/s", Range::above(0),
           "move to target: cruise speed (capped at the robot's)"},
          {"target_slow_distance", &O::target_slow_distance, "m", Range::above(0),
           "move to target: speed falls to a quarter within this distance of the target"},
          {"wander_speed", &O::wander_speed, "m/s", Range::above(0), "wander: cruise speed"},
          {"wander_change_cycles", &O::wander_change_cycles, "", Range::at_least(1),
           "wander: cycles between draws of the preferred direction"},
          {"go_back_stall_cycles", &O::go_back_stall_cycles, "", Range::at_least(1),
           "go back: cycles of forward command without progress that make a stall"},
          {"go_back_cycles", &O::go_back_cycles, "", Range::at_least(1),
           "go back: cycles spent reversing"},
          {"go_back_speed", &O::go_back_speed, "m/s", Range::above(0), "go back: reversing speed"},
          {"avoid_speed", &O::avoid_speed, "m/s", Range::above(0),
           "avoid obstacles (VFF): cruise speed while avoiding"},
          {"avoid_engage_distance", &O::avoid_engage_distance, "m", Range::above(0),
           "avoid obstacles: takes over when a certain cell is this close to the footprint"},
          {"avoid_release_distance", &O::avoid_release_distance, "m", Range::above(0),
           "avoid obstacles: hands back once the nearest cell is farther than this"},
          {"avoid_repulsion_scale", &O::avoid_repulsion_scale, "", Range::above(0),
           "avoid obstacles: force of a fully certain cell at 1 m, relative to the target's pull"},
          {"avoid_time_constant", &O::avoid_time_constant, "s", Range::at_least(0),
           "avoid obstacles: low-pass time constant of the resultant's direction (damps the "
           "corridor oscillation VFF is known for; 0: no filter)"},
          {"avoid_dead_band", &O::avoid_dead_band, "rad", Range::at_least(0),
           "avoid obstacles: heading errors smaller than this steer straight"},
          {"shunt_leg", &O::shunt_leg, "m", Range::at_least(0),
           "Ackermann: a way behind the robot is turned to where it stands, in legs forward and "
           "in reverse of this length at full lock (0: it circles at full lock)"},
      }};
  return s;
}

std::unique_ptr<Behaviour> make_behaviour(BehaviourKind kind, const VitalOptions& o,
                                          const RobotModel& robot, std::uint64_t seed) {
  switch (kind) {
    case BehaviourKind::Stop:
      return std::make_unique<StopBehaviour>(
          StopBehaviour::Options{.safety_distance = o.stop_safety_distance,
                                 .sector_half_angle = o.stop_sector_deg * std::numbers::pi / 180,
                                 .sweep_horizon = o.stop_sweep_s,
                                 .sweep_margin = o.stop_sweep_margin});
    case BehaviourKind::Wander:
      return std::make_unique<WanderBehaviour>(
          WanderBehaviour::Options{.cruise_speed = o.wander_speed,
                                   .change_cycles = o.wander_change_cycles},
          seed);
    case BehaviourKind::AvoidObstacles: {
      AvoidObstaclesBehaviour::Options a;
      a.cruise_speed = o.avoid_speed;
      a.engage_distance = o.avoid_engage_distance;
      a.release_distance = o.avoid_release_distance;
      a.repulsion_scale = o.avoid_repulsion_scale;
      a.direction_time_constant = o.avoid_time_constant;
      a.dead_band = o.avoid_dead_band;
      a.shunt_leg = o.shunt_leg;
      return std::make_unique<AvoidObstaclesBehaviour>(a, robot);
    }
    case BehaviourKind::MoveToTarget: {
      MoveToTargetBehaviour::Options m;
      m.cruise_speed = o.target_speed;
      m.slow_distance = o.target_slow_distance;
      m.shunt_leg = o.shunt_leg;
      return std::make_unique<MoveToTargetBehaviour>(m);
    }
    case BehaviourKind::GoBack: {
      GoBackBehaviour::Options g;
      g.stall_cycles = o.go_back_stall_cycles;
      g.back_cycles = o.go_back_cycles;
      g.back_speed = o.go_back_speed;
      return std::make_unique<GoBackBehaviour>(g);
    }
  }
  throw std::logic_error("vital: unhandled behaviour kind");
}

}  // namespace hycar::vital
