#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "hycar/vital/move_to_target_behaviour.h"

using namespace hycar;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;
using vital::MoveToTargetBehaviour;
using vital::VitalContext;

namespace {

RobotModel robot_with(Drive drive) {
  RobotModel r;
  r.drive = drive;
  r.length = 0.08;
  r.width = 0.06;
  r.wheelbase = 0.06;
  r.max_speed = 0.2;
  r.max_turn = drive == Drive::Ackermann ? 0.6 : 2.0;
  r.cycle_time = 0.1;
  return r;
}

// The robot's motion under a command for dt, noise-free: a bicycle (Ackermann, turn = steering
// angle) or a unicycle (differential, turn = rate).
TPose2D pose_after(const RobotModel& r, const TPose2D& p, const Command& c, double dt) {
  const double rate =
      r.drive == Drive::Ackermann ? c.speed * std::tan(c.turn) / r.wheelbase : c.turn;
  const double phi = p.phi + rate * dt / 2;
  return {p.x + c.speed * dt * std::cos(phi), p.y + c.speed * dt * std::sin(phi),
          std::remainder(p.phi + rate * dt, 2 * std::numbers::pi)};
}

// The encoders' report of a move from `from` to `to`: the displacement in the frame of `from`.
SensorFrame moved(const TPose2D& from, const TPose2D& to) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  SensorFrame f;
  f.odometry = {std::cos(from.phi) * dx + std::sin(from.phi) * dy,
                -std::sin(from.phi) * dx + std::cos(from.phi) * dy,
                std::remainder(to.phi - from.phi, 2 * std::numbers::pi)};
  return f;
}

struct Trip {
  TPose2D pose{0, 0, 0};
  Command last{};
  int cycles = 0;
  double farthest = 0;  // from the start, while the target was more than 60 degrees off
};

// Drives `move` from the origin, heading along x, until it lets go or `limit` cycles pass.
Trip drive_to(MoveToTargetBehaviour& move, const RobotModel& robot, const TPoint2D& target,
              int limit) {
  Trip d;
  SensorFrame frame;
  for (; d.cycles < limit; ++d.cycles) {
    const auto p = move.propose(frame, {robot, d.last, d.pose, target});
    if (!p.engaged)
      break;
    const double bearing = std::remainder(
        std::atan2(target.y - d.pose.y, target.x - d.pose.x) - d.pose.phi, 2 * std::numbers::pi);
    if (std::abs(bearing) > std::numbers::pi / 3)
      d.farthest = std::max(d.farthest, std::hypot(d.pose.x, d.pose.y));
    d.last = p.command;
    const TPose2D next = pose_after(robot, d.pose, p.command, robot.cycle_time);
    frame = moved(d.pose, next);
    d.pose = next;
  }
  return d;
}

}  // namespace

TEST_CASE("move to target: nothing to do without an estimate or a target, or once there",
          "[vital]") {
  const RobotModel robot = robot_with(Drive::Ackermann);
  MoveToTargetBehaviour move({});
  CHECK_FALSE(move.propose({}, {robot, {}, std::nullopt, TPoint2D{1, 0}}).engaged);
  CHECK_FALSE(move.propose({}, {robot, {}, TPose2D{0, 0, 0}, std::nullopt}).engaged);
  CHECK_FALSE(move.propose({}, {robot, {}, TPose2D{0, 0, 0}, TPoint2D{0.01, 0}}).engaged);
}

TEST_CASE("move to target: straight ahead goes straight, to the left turns left", "[vital]") {
  for (const Drive d : {Drive::Ackermann, Drive::Differential}) {
    const RobotModel robot = robot_with(d);
    MoveToTargetBehaviour move({});
    const auto ahead = move.propose({}, {robot, {}, TPose2D{0, 0, 0}, TPoint2D{1, 0}});
    REQUIRE(ahead.engaged);
    CHECK(ahead.command.turn == Approx(0).margin(1e-12));
    CHECK(ahead.command.speed == Approx(0.1));
    const auto left = move.propose({}, {robot, {}, TPose2D{0, 0, 0}, TPoint2D{0.5, 0.5}});
    CHECK(left.command.turn > 0);
    const auto right = move.propose({}, {robot, {}, TPose2D{0, 0, 0}, TPoint2D{0.5, -0.5}});
    CHECK(right.command.turn < 0);
    CHECK(std::abs(left.command.turn) <= robot.max_turn);
  }
}

TEST_CASE("move to target: a target behind turns a differential robot on the spot", "[vital]") {
  const RobotModel robot = robot_with(Drive::Differential);
  MoveToTargetBehaviour move({});
  const auto p = move.propose({}, {robot, {}, TPose2D{0, 0, 0}, TPoint2D{-1, 0.1}});
  CHECK(p.command.speed == 0.0);
  CHECK(p.command.turn == Approx(robot.max_turn));
  const RobotModel car = robot_with(Drive::Ackermann);
  MoveToTargetBehaviour::Options circling;
  circling.shunt_leg = 0;
  MoveToTargetBehaviour circle(circling);
  const auto q = circle.propose({}, {car, {}, TPose2D{0, 0, 0}, TPoint2D{-1, -0.1}});
  CHECK(q.command.turn == Approx(-car.max_turn));
  CHECK(q.command.speed > 0);
}

TEST_CASE("move to target: a car turns round to a target behind it where it stands", "[vital]") {
  const RobotModel car = robot_with(Drive::Ackermann);
  MoveToTargetBehaviour shunting({});
  // The first leg reverses, with the wheels turned away from the side the target is on.
  const auto first = shunting.propose({}, {car, {}, TPose2D{0, 0, 0}, TPoint2D{-0.3, -0.05}});
  CHECK(first.command.speed < 0);
  CHECK(first.command.turn == Approx(car.max_turn));

  for (const TPoint2D target : {TPoint2D{-0.3, 0.05}, TPoint2D{-0.3, -0.05}, TPoint2D{-0.1, 0.2}}) {
    INFO("target " << target.x << ", " << target.y);
    MoveToTargetBehaviour shunt({});
    const Trip shunted = drive_to(shunt, car, target, 2000);
    MoveToTargetBehaviour::Options circling;
    circling.shunt_leg = 0;
    MoveToTargetBehaviour circle(circling);
    const Trip circled = drive_to(circle, car, target, 2000);
    CHECK(shunted.cycles < 2000);
    CHECK(std::hypot(shunted.pose.x - target.x, shunted.pose.y - target.y) <= 0.021);
    // Turning round, the car keeps within about a leg and a half of where it started; circling
    // at full lock (turning radius 8.8 cm) it swings out across the circle's diameter.
    CHECK(shunted.farthest < 0.07);
    CHECK(circled.farthest > 0.12);
  }
}

TEST_CASE("move to target: both drives reach targets all around, slowing at the end", "[vital]") {
  for (const Drive d : {Drive::Ackermann, Drive::Differential}) {
    const RobotModel robot = robot_with(d);
    MoveToTargetBehaviour move({});
    for (const TPoint2D target : {TPoint2D{1.0, 0.0}, TPoint2D{0.6, 0.8}, TPoint2D{-0.5, 0.7},
                                  TPoint2D{-0.8, -0.6}, TPoint2D{0.2, -1.0}}) {
      const Trip done = drive_to(move, robot, target, 600);
      INFO("drive " << static_cast<int>(d) << ", target " << target.x << ", " << target.y);
      CHECK(done.cycles < 600);
      CHECK(std::hypot(done.pose.x - target.x, done.pose.y - target.y) <= 0.021);
      CHECK(std::abs(done.last.speed) < 0.1);  // it slowed down on the way in
    }
  }
}
