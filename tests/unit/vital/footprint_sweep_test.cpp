#include <catch2/catch.hpp>

#include <vector>

#include "hycar/vital/footprint_sweep.h"
#include "support/ring_robot.h"

using namespace hycar;
using vital::FootprintSweep;

namespace {

// Echoes along a wall parallel to the robot's x axis at `y`, from behind its tail to past its
// nose (the footprint is 8 x 6 cm, its sides at y = +-3 cm).
std::vector<mrpt::math::TPoint2D> wall_along(double y) {
  std::vector<mrpt::math::TPoint2D> points;
  for (int i = -6; i <= 6; ++i)
    points.push_back({0.01 * i, y});
  return points;
}

}  // namespace

TEST_CASE(
    "footprint sweep: turning beside a wall swings a corner into it, driving along it does not",
    "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();  // Ackermann, reference at the rear axle
  const FootprintSweep left_wall(robot, wall_along(0.045), 0.03, 0.5);
  REQUIRE_FALSE(left_wall.empty());
  CHECK_FALSE(left_wall.closes_in({0.05, 0}));
  CHECK_FALSE(left_wall.closes_in({-0.05, 0}));
  // Turning right, the robot turns about its rear axle: its tail swings left, into the wall.
  CHECK(left_wall.closes_in({0.05, -0.6}));
  CHECK(left_wall.closes_in({0.05, 0.6}));  // and turning left, its nose does
  CHECK(left_wall.closes_in({-0.05, 0.6}));
  CHECK_FALSE(left_wall.closes_in({0, 0}));
  // On the right, a right turn swings the nose into the wall.
  const FootprintSweep right_wall(robot, wall_along(-0.045), 0.03, 0.5);
  CHECK(right_wall.closes_in({0.05, -0.6}));
}

TEST_CASE("footprint sweep: the nearest safe command keeps the speed and as much turn as it can",
          "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  // An obstacle beside the tail only: a right turn swings the tail into it, so the turn is cut
  // back, to as much of it as stays clear.
  std::vector<mrpt::math::TPoint2D> by_tail = {{-0.04, 0.04}, {-0.03, 0.04}};
  const FootprintSweep sweep(robot, by_tail, 0.03, 0.5);
  const Command wanted{0.05, -0.6};
  REQUIRE(sweep.closes_in(wanted));
  const Command safe = sweep.nearest_safe(wanted);
  CHECK(safe.speed == wanted.speed);
  CHECK(safe.turn <= 0.0);
  CHECK(safe.turn > wanted.turn);
  CHECK_FALSE(sweep.closes_in(safe));
  // What lies straight ahead is the stop behaviour's front check, not the sweep's: driving
  // straight at it is no turn to narrow.
  const FootprintSweep ahead(robot, {{0.05, 0.0}}, 0.03, 0.5);
  CHECK_FALSE(ahead.closes_in({0.05, 0}));
  CHECK(ahead.nearest_safe({0.05, 0}).speed == 0.05);
}

TEST_CASE(
    "footprint sweep: echoes beyond the margin do not count, a differential robot turning "
    "on the spot swings its corners",
    "[vital]") {
  RobotModel robot = hycar::test::ring_robot();
  CHECK(FootprintSweep(robot, wall_along(0.07), 0.03, 0.5).empty());
  robot.drive = Drive::Differential;
  const FootprintSweep left_wall(robot, wall_along(0.04), 0.03, 0.5);
  CHECK(left_wall.closes_in({0, 1.0}));
  CHECK(left_wall.closes_in({0, -1.0}));
  CHECK_FALSE(left_wall.closes_in({0.05, 0}));
}
