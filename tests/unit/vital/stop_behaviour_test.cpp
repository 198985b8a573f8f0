#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "hycar/vital/stop_behaviour.h"
#include "support/ring_robot.h"

using namespace hycar;
using vital::StopBehaviour;
using vital::VitalContext;

namespace {

// Every sonar reads what a straight wall `distance` ahead of the robot's centre (or behind,
// for a negative distance) gives along its axis; sonars that point away read max range.
SensorFrame wall_at(const RobotModel& robot, double distance) {
  SensorFrame frame;
  for (const auto& m : robot.mounts) {
    const double c = std::cos(m.theta);
    double range = m.max_range;
    if (c * distance > 1e-9) {
      const double r = (distance - m.x) / c;
      if (r > 0 && r < m.max_range)
        range = r;
    }
    frame.readings.push_back({m.sensor, m.beam, range});
  }
  return frame;
}

}  // namespace

TEST_CASE("stop: the robot halts before a wall ahead, and only then", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  StopBehaviour stop({.safety_distance = 0.03});
  const VitalContext forward{robot, {0.1, 0}, {}, {}};
  // The front edge is 4 cm from the centre: a wall at 6 cm leaves 2 cm, inside the margin.
  const auto close = stop.propose(wall_at(robot, 0.06), forward);
  CHECK(close.engaged);
  CHECK(close.veto);
  CHECK(close.vetoes == vital::Motion::Forward);
  CHECK(close.command.speed == 0.0);
  CHECK_FALSE(stop.propose(wall_at(robot, 0.20), forward).engaged);
  // 6 cm left: clear, even counting the edges of the side sonars' cones, which put the echo
  // of a slanted reading up to about 7 mm nearer than its axis does.
  CHECK_FALSE(stop.propose(wall_at(robot, 0.10), forward).engaged);
  CHECK(stop.propose(wall_at(robot, 0.065), forward).engaged);  // 2.5 cm left
}

TEST_CASE("stop: what is behind forbids reversing only, walls both ways forbid any motion",
          "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  StopBehaviour stop({.safety_distance = 0.03});
  const auto behind = stop.propose(wall_at(robot, -0.06), {robot, {0.1, 0}, {}, {}});
  CHECK(behind.engaged);
  CHECK(behind.vetoes == vital::Motion::Reverse);
  SensorFrame both = wall_at(robot, 0.06);
  const SensorFrame back = wall_at(robot, -0.06);
  for (std::size_t i = 0; i < both.readings.size(); ++i)
    both.readings[i].range = std::min(both.readings[i].range, back.readings[i].range);
  CHECK(stop.propose(both, {robot, {0.1, 0}, {}, {}}).vetoes == vital::Motion::Any);
}

TEST_CASE("stop: a bump halts the robot whatever the sensors read", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  StopBehaviour stop({});
  SensorFrame frame = wall_at(robot, 0.5);
  CHECK_FALSE(stop.propose(frame, {robot, {0.1, 0}, {}, {}}).engaged);
  frame.bumped = true;
  CHECK(stop.propose(frame, {robot, {0.1, 0}, {}, {}}).engaged);
  CHECK(stop.propose(frame, {robot, {0.1, 0}, {}, {}}).vetoes == vital::Motion::Any);
}

TEST_CASE("stop: readings of unknown sensors and max-range readings are ignored", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  StopBehaviour stop({});
  SensorFrame frame;
  frame.readings = {{99, 0, 0.01}, {0, 0, 1.0}, {0, 3, 0.01}};
  CHECK_FALSE(stop.propose(frame, {robot, {0.1, 0}, {}, {}}).engaged);
}

TEST_CASE("stop: an obstacle beside the robot narrows a turn that would swing into it", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  StopBehaviour stop({.safety_distance = 0.03});
  // A wall 1.5 cm left of the footprint's side, along the whole robot.
  SensorFrame frame;
  for (const auto& m : robot.mounts) {
    const double s = std::sin(m.theta);
    const double r = s > 0.3 ? (0.045 - m.y) / s : m.max_range;
    frame.readings.push_back({m.sensor, m.beam, std::min(r, m.max_range)});
  }
  const auto beside = stop.propose(frame, {robot, {0.05, -0.6}, {}, {}});
  REQUIRE(beside.engaged);
  CHECK(beside.vetoes == vital::Motion::None);
  REQUIRE(beside.sweep);
  CHECK(beside.sweep->closes_in({0.05, -0.6}));
  CHECK_FALSE(beside.sweep->closes_in({0.05, 0}));
  // Without the sweep, the sides are not watched.
  StopBehaviour ahead_only({.safety_distance = 0.03, .sweep_horizon = 0});
  CHECK_FALSE(ahead_only.propose(frame, {robot, {0.05, -0.6}, {}, {}}).engaged);
}
