#include <catch2/catch.hpp>

#include <memory>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/deliberative/reachable.h"
#include "hycar/functional/mission.h"
#include "hycar/maps/environment.h"
#include "support/blueprints.h"
#include "support/temp_dir.h"

using namespace hycar;
using mrpt::math::TPoint2D;

namespace {

// Two rooms of 2 x 1.5 m joined by a 0.8 m doorway (test::write_two_rooms), for a robot of
// `robot_radius`.
std::shared_ptr<const deliberative::PlanningMap> two_rooms_planning_map(double robot_radius) {
  test::TempDir dir;
  test::write_two_rooms(dir.file("rooms.dxf"), {});
  const auto config = config::ConfigFile::from_text(
      "[grid]\nresolution = 0.02\nrobot_radius = " + std::to_string(robot_radius) + "\n", "r.ini");
  const auto env = std::make_shared<const maps::Environment>(
      maps::Environment::build(dir.file("rooms.dxf"), maps::MapsConfig::load(config), true));
  return std::make_shared<const deliberative::PlanningMap>(env);
}

functional::MissionOptions mission_to(const std::string& goal) {
  functional::MissionOptions m;
  m.goals = {goal};
  return m;
}

}  // namespace

TEST_CASE("a robot that fits the doorway reaches the other room", "[functional][reachable]") {
  const auto map = two_rooms_planning_map(0.2);
  const auto reached = deliberative::reachable_cells(*map, {1.0, 0.8});
  CHECK(reached[static_cast<std::size_t>(map->cell_at({3.2, 0.8}))] == 1);
  CHECK_NOTHROW(functional::check_reachable(*map, {1.0, 0.8}, {{3.2, 0.8}}, mission_to("3.2 0.8"),
                                            0.2, "r.ini"));
}

TEST_CASE("a goal behind a doorway narrower than the robot is refused in one line",
          "[functional][reachable]") {
  // 0.45 m of radius: 0.9 m across, wider than the 0.8 m doorway, and still room to stand in
  // both rooms (1.5 m deep).
  const auto map = two_rooms_planning_map(0.45);
  const auto reached = deliberative::reachable_cells(*map, {1.0, 0.8});
  CHECK(reached[static_cast<std::size_t>(map->cell_at({1.1, 0.8}))] == 1);
  CHECK(reached[static_cast<std::size_t>(map->cell_at({3.2, 0.8}))] == 0);
  CHECK_THROWS_WITH(functional::check_reachable(*map, {1.0, 0.8}, {{3.2, 0.8}},
                                                mission_to("Room B"), 0.45, "r.ini"),
                    Catch::Contains("r.ini: [mission] goals goal 1: 'Room B'") &&
                        Catch::Contains("narrower than the robot, 0.90 m across"));
}
