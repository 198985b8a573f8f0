#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "hycar/vital/go_back_behaviour.h"
#include "support/ring_robot.h"

using namespace hycar;
using vital::GoBackBehaviour;
using vital::VitalContext;

namespace {

SensorFrame moving(double step, double range = 1.0) {
  SensorFrame f;
  f.odometry = {step, 0, 0};
  for (int i = 0; i < 16; ++i)
    f.readings.push_back({i, 0, range});
  return f;
}

}  // namespace

TEST_CASE("go back: progress keeps it quiet", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  GoBackBehaviour back({});
  for (int c = 0; c < 50; ++c)
    CHECK_FALSE(back.propose(moving(0.01), {robot, {0.1, 0}, {}, {}}).engaged);
}

TEST_CASE("go back: a stall under a forward command backs the robot up, then lets go", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  GoBackBehaviour back({.stall_cycles = 10, .back_cycles = 5});
  int first = -1;
  for (int c = 0; c < 10; ++c) {
    if (back.propose(moving(0.0), {robot, {0.1, 0.3}, {}, {}}).engaged && first < 0)
      first = c;
  }
  CHECK(first == 9);  // the tenth cycle without progress
  // Reversing, steering against the last left turn, for the rest of its cycles.
  int reversing = 1;
  for (int c = 0; c < 10; ++c) {
    const auto p = back.propose(moving(0.0), {robot, {-0.05, -0.6}, {}, {}});
    if (!p.engaged)
      break;
    CHECK(p.command.speed < 0);
    CHECK(p.command.turn == Approx(-0.6));
    ++reversing;
  }
  CHECK(reversing == 5);
}

TEST_CASE("go back: held at a wall while turning right, it backs up steering left", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  GoBackBehaviour back({.stall_cycles = 10, .back_cycles = 5});
  // The stop behaviour halts the robot (command 0, 0) while the behaviours want a right turn.
  const VitalContext held{robot, {0.0, 0.0}, {}, {}, {0.05, -0.6}};
  vital::Proposal p;
  for (int c = 0; c < 10; ++c)
    p = back.propose(moving(0.0), held);
  REQUIRE(p.engaged);
  CHECK(p.command.speed < 0);
  // Reversing with the wheels left turns the heading right, as the forward leg did.
  CHECK(p.command.turn == Approx(robot.max_turn));
}

TEST_CASE("go back: standing still on purpose is no stall", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  GoBackBehaviour back({});
  for (int c = 0; c < 50; ++c)
    CHECK_FALSE(back.propose(moving(0.0), {robot, {0.0, 0}, {}, {}}).engaged);
}

TEST_CASE("go back: boxed in ahead and on both sides, it reverses at once", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  GoBackBehaviour back({});
  // 2 cm past the footprint everywhere: ahead, left and right.
  SensorFrame frame = moving(0.01, 0.035);
  CHECK(back.propose(frame, {robot, {0.1, 0}, {}, {}}).engaged);
  GoBackBehaviour open_side({});
  for (int i = 0; i < 16; ++i) {
    const double a = 2 * std::numbers::pi * i / 16;
    if (std::sin(a) < -0.5)
      frame.readings[static_cast<std::size_t>(i)].range = 1.0;  // the right side is open
  }
  CHECK_FALSE(open_side.propose(frame, {robot, {0.1, 0}, {}, {}}).engaged);
}
