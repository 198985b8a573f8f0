#include "hycar/controller/derived_defaults.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hycar/controller/controller_config.h"

namespace hycar::controller {

RobotScale RobotScale::of(const RobotModel& robot, double cell) {
  RobotScale s;
  s.radius = std::hypot(robot.length, robot.width) / 2;
  s.length = robot.length;
  s.max_speed = robot.max_speed;
  // Half the top speed: the margin to accelerate, turn and avoid within. (A footprint's
  // diameter a second, at most the top speed, drove the person-sized office robot at 0.5 m/s
  // with a 35 cm stop distance and VFF engaged at 75 cm: it stalled in doorways and reached
  // 1.7 goals of 4 on average over 10 seeds, against 3.6 at half speed.)
  s.cruise = robot.max_speed / 2;
  s.acceleration = robot.max_acceleration;
  s.cycle = robot.cycle_time;
  for (const SensorMount& m : robot.mounts)
    s.range = std::max(s.range, m.max_range);
  s.cell = cell;
  return s;
}

std::string RobotScale::describe() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "R = %.4g m, L = %.4g m, vmax = %.4g m/s, v = %.4g m/s, a = %.4g m/s^2, "
                "dt = %.4g s, rho = %.4g m, c = %.4g m",
                radius, length, max_speed, cruise, acceleration, cycle, range, cell);
  return buf;
}

namespace {

using S = RobotScale;
using C = HycarConfig;

}  // namespace

// The formulas give the paper's robot (8 x 6 cm, 0.2 m/s, 1 m/s^2, 0.1 s cycles, 1 m sonars, 1 cm
// cells) the values it was tuned with in the Trinity arena, so that its results stand, and scale
// them with the robot: lengths with its footprint or its stopping distance, speeds with its
// top speed, times with the cycle, sensing ranges with its sensors' reach.
const std::vector<DerivedDefault>& derived_defaults() {
  static const std::vector<DerivedDefault> all{
      {"grid", "robot_radius", "m", "R", "the footprint's circumradius: the configuration space",
       [](const S& s, const C&) { return s.radius; },
       [](C& c, double v) { c.maps.grid.robot_radius = v; }},
      {"vital", "stop_safety_distance", "m", "2 (v^2 / 2a + v dt)",
       "braking from cruise plus a cycle's travel before the command acts, doubled for the "
       "range noise and the cone's width",
       [](const S& s, const C&) {
         return 2 * (s.cruise * s.cruise / (2 * s.acceleration) + s.cruise * s.cycle);
       },
       [](C& c, double v) { c.vital.stop_safety_distance = v; }},
      {"vital", "stop_sweep_s", "s", "2 dt", "two cycles of a turn's arc",
       [](const S& s, const C&) { return 2 * s.cycle; },
       [](C& c, double v) { c.vital.stop_sweep_s = v; }},
      {"vital", "target_speed", "m/s", "v", "cruise: half the top speed",
       [](const S& s, const C&) { return s.cruise; },
       [](C& c, double v) { c.vital.target_speed = v; }},
      {"vital", "target_slow_distance", "m", "3 R", "three footprint radii from the target",
       [](const S& s, const C&) { return 3 * s.radius; },
       [](C& c, double v) { c.vital.target_slow_distance = v; }},
      {"vital", "wander_speed", "m/s", "0.4 vmax", "a little below cruise",
       [](const S& s, const C&) { return 0.4 * s.max_speed; },
       [](C& c, double v) { c.vital.wander_speed = v; }},
      {"vital", "go_back_speed", "m/s", "v / 2", "half cruise, reversing blind",
       [](const S& s, const C&) { return s.cruise / 2; },
       [](C& c, double v) { c.vital.go_back_speed = v; }},
      {"vital", "avoid_speed", "m/s", "v", "cruise", [](const S& s, const C&) { return s.cruise; },
       [](C& c, double v) { c.vital.avoid_speed = v; }},
      {"vital", "avoid_engage_distance", "m", "1.5 s v", "a second and a half at cruise",
       [](const S& s, const C&) { return 1.5 * s.cruise; },
       [](C& c, double v) { c.vital.avoid_engage_distance = v; }},
      {"vital", "avoid_release_distance", "m", "avoid_engage_distance + R",
       "a footprint radius past where it engaged",
       [](const S& s, const C& c) { return c.vital.avoid_engage_distance + s.radius; },
       [](C& c, double v) { c.vital.avoid_release_distance = v; }},
      {"vital", "avoid_time_constant", "s", "3 dt", "three cycles",
       [](const S& s, const C&) { return 3 * s.cycle; },
       [](C& c, double v) { c.vital.avoid_time_constant = v; }},
      {"vital", "shunt_leg", "m", "L / 2", "half the footprint's length",
       [](const S& s, const C&) { return s.length / 2; },
       [](C& c, double v) { c.vital.shunt_leg = v; }},
      {"functional", "recover_s", "s", "30 dt", "thirty cycles",
       [](const S& s, const C&) { return 30 * s.cycle; },
       [](C& c, double v) { c.functional.recover_s = v; }},
      {"functional", "replan_progress_m", "m", "5 R", "five footprint radii nearer the goal",
       [](const S& s, const C&) { return 5 * s.radius; },
       [](C& c, double v) { c.functional.replan_progress_m = v; }},
      {"functional", "lookahead", "m", "1 s v", "a second ahead at cruise",
       [](const S& s, const C&) { return s.cruise * 1.0; },
       [](C& c, double v) { c.functional.lookahead = v; }},
      {"functional", "overlay_max_range", "m", "0.8 rho",
       "the readings the sensors trust: four fifths of their reach",
       [](const S& s, const C&) { return 0.8 * s.range; },
       [](C& c, double v) { c.functional.overlay_max_range = v; }},
      {"functional", "blocked_ahead", "m", "0.75 overlay_max_range",
       "the plan ahead is checked within the overlay's reach",
       [](const S&, const C& c) { return 0.75 * c.functional.overlay_max_range; },
       [](C& c, double v) { c.functional.blocked_ahead = v; }},
      {"functional", "blocked_persist_s", "s", "5 dt", "five cycles",
       [](const S& s, const C&) { return 5 * s.cycle; },
       [](C& c, double v) { c.functional.blocked_persist_s = v; }},
      {"functional", "stall_s", "s", "100 dt", "a hundred cycles",
       [](const S& s, const C&) { return 100 * s.cycle; },
       [](C& c, double v) { c.functional.stall_s = v; }},
      {"functional", "progress_m", "m", "0.6 R", "three fifths of a footprint radius",
       [](const S& s, const C&) { return 0.6 * s.radius; },
       [](C& c, double v) { c.functional.progress_m = v; }},
      {"localizer", "certainty_radius", "m", "max(R, 2 c)",
       "a footprint radius, and no less than two cells, the finest the tables tell poses apart",
       [](const S& s, const C&) { return std::max(s.radius, 2 * s.cell); },
       [](C& c, double v) { c.localizer.certainty_radius = v; }},
      {"localizer", "grouped_radius", "m", "max(R, 2 c)", "as certainty_radius",
       [](const S& s, const C&) { return std::max(s.radius, 2 * s.cell); },
       [](C& c, double v) { c.localizer.grouped_radius = v; }},
      {"localizer", "localized_dispersion", "m", "max(R, 2 c)", "as certainty_radius",
       [](const S& s, const C&) { return std::max(s.radius, 2 * s.cell); },
       [](C& c, double v) { c.localizer.localized_dispersion = v; }},
      {"localizer", "cluster_radius", "m", "2 max(R, 2 c)", "twice certainty_radius",
       [](const S& s, const C&) { return 2 * std::max(s.radius, 2 * s.cell); },
       [](C& c, double v) { c.localizer.cluster_radius = v; }},
      {"mission", "goal_tolerance", "m", "R", "a footprint radius from the goal",
       [](const S& s, const C&) { return s.radius; },
       [](C& c, double v) { c.mission.goal_tolerance = v; }},
  };
  return all;
}

const DerivedDefault* derived_default(const std::string& section, const std::string& key) {
  for (const auto& d : derived_defaults()) {
    if (section == d.section && key == d.key)
      return &d;
  }
  return nullptr;
}

}  // namespace hycar::controller
