#include <catch2/catch.hpp>

#include "hycar/config/config_file.h"
#include "hycar/controller/controller_config.h"
#include "hycar/controller/derived_defaults.h"
#include "hycar/core/input_error.h"

using namespace hycar;
using namespace hycar::controller;

namespace {

HycarConfig config_of(const std::string& extra) {
  const auto file =
      config::ConfigFile::from_text("[world]\nmap = maps/trinity.dxf\n" + extra, "derived.ini");
  return HycarConfig::load(file, ".", "1 1 0");
}

// A robot with a ring of `count` sonars reaching `range`.
RobotModel robot(double length, double width, double max_speed, double range, int count = 16) {
  RobotModel r;
  r.length = length;
  r.width = width;
  r.max_speed = max_speed;
  r.max_acceleration = 1.0;
  r.cycle_time = 0.1;
  for (int i = 0; i < count; ++i)
    r.mounts.push_back({.sensor = i, .max_range = range});
  return r;
}

}  // namespace

TEST_CASE("the paper's robot derives the defaults it was tuned with", "[controller][derived]") {
  const HycarConfig fixed = config_of("");
  HycarConfig derived = fixed;
  derived.derive(robot(0.08, 0.06, 0.2, 1.0));
  CHECK(derived.derivation.size() == derived_defaults().size() + 1);
  CHECK(derived.maps.grid.robot_radius == fixed.maps.grid.robot_radius);
  const auto& v = derived.vital;
  const auto& f = fixed.vital;
  CHECK(v.stop_safety_distance == f.stop_safety_distance);
  CHECK(v.stop_sweep_s == f.stop_sweep_s);
  CHECK(v.target_speed == f.target_speed);
  CHECK(v.target_slow_distance == f.target_slow_distance);
  CHECK(v.wander_speed == f.wander_speed);
  CHECK(v.go_back_speed == f.go_back_speed);
  CHECK(v.avoid_speed == f.avoid_speed);
  CHECK(v.avoid_engage_distance == f.avoid_engage_distance);
  CHECK(v.avoid_release_distance == f.avoid_release_distance);
  CHECK(v.avoid_time_constant == f.avoid_time_constant);
  CHECK(v.shunt_leg == f.shunt_leg);
  const auto& g = derived.functional;
  const auto& h = fixed.functional;
  CHECK(g.recover_s == h.recover_s);
  CHECK(g.replan_progress_m == h.replan_progress_m);
  CHECK(g.lookahead == h.lookahead);
  CHECK(g.overlay_max_range == h.overlay_max_range);
  CHECK(g.blocked_ahead == h.blocked_ahead);
  CHECK(g.blocked_persist_s == h.blocked_persist_s);
  CHECK(g.stall_s == h.stall_s);
  CHECK(g.progress_m == h.progress_m);
  CHECK(derived.mission.goal_tolerance == fixed.mission.goal_tolerance);
  CHECK(derived.localizer.certainty_radius == fixed.localizer.certainty_radius);
  CHECK(derived.localizer.grouped_radius == fixed.localizer.grouped_radius);
  CHECK(derived.localizer.localized_dispersion == fixed.localizer.localized_dispersion);
  CHECK(derived.localizer.cluster_radius == fixed.localizer.cluster_radius);
}

TEST_CASE("a person-sized robot's defaults follow from its size, speed and sensors",
          "[controller][derived]") {
  HycarConfig c = config_of("");
  c.derive(robot(0.45, 0.38, 0.5, 3.0));
  const double R = std::hypot(0.45, 0.38) / 2;
  CHECK(c.maps.grid.robot_radius == Approx(R).margin(1e-6));
  // Cruise is half its top speed. Braking from it at 1 m/s^2 takes 3.1 cm, and a cycle 2.5 cm:
  // doubled, 11.25 cm.
  CHECK(c.vital.target_speed == Approx(0.25));
  CHECK(c.vital.stop_safety_distance == Approx(0.1125).margin(1e-6));
  CHECK(c.functional.lookahead == Approx(0.25));
  CHECK(c.functional.overlay_max_range == Approx(2.4));
  CHECK(c.functional.blocked_ahead == Approx(1.8));
  CHECK(c.vital.avoid_release_distance == Approx(0.375 + R).margin(1e-6));
  CHECK(c.mission.goal_tolerance == Approx(R).margin(1e-6));
}

TEST_CASE("a key the configuration sets is kept, and what follows from it uses it",
          "[controller][derived]") {
  HycarConfig c = config_of("[vital]\navoid_engage_distance = 0.08\n[grid]\nrobot_radius = 0.33\n");
  c.derive(robot(0.45, 0.38, 0.5, 3.0));
  CHECK(c.vital.avoid_engage_distance == 0.08);
  CHECK(c.maps.grid.robot_radius == 0.33);
  CHECK(c.vital.avoid_release_distance == Approx(0.08 + std::hypot(0.45, 0.38) / 2).margin(1e-6));
  CHECK(c.derivation.size() == derived_defaults().size() - 1);
}

TEST_CASE("a robot without range sensors has no reach to derive the overlay's from",
          "[controller][derived]") {
  HycarConfig c = config_of("");
  CHECK_THROWS_WITH(
      c.derive(robot(0.45, 0.38, 0.5, 3.0, 0)),
      Catch::Contains("[functional] overlay_max_range") || Catch::Contains("overlay_max_range"));
}

TEST_CASE("a release distance set below the engage distance the robot derives is refused",
          "[controller][derived]") {
  HycarConfig c = config_of("[vital]\navoid_release_distance = 0.2\n");
  CHECK_THROWS_WITH(c.derive(robot(0.45, 0.38, 0.5, 3.0)),
                    Catch::Contains("avoid_release_distance") &&
                        Catch::Contains("smaller than avoid_engage_distance"));
}
