#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "hycar/vital/arbitrator.h"
#include "hycar/vital/avoid_obstacles_behaviour.h"
#include "hycar/vital/move_to_target_behaviour.h"
#include "hycar/vital/steering_oscillation.h"
#include "hycar/vital/stop_behaviour.h"
#include "support/ring_robot.h"
#include "support/toy_world.h"

using namespace hycar;
using hycar::test::ToyRobot;
using hycar::test::ToyWorld;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;
using vital::AvoidObstaclesBehaviour;

namespace {

// The paper's robot at the experiments' default cycle (simulator [run] cycle_time).
RobotModel car() {
  RobotModel r = hycar::test::ring_robot();
  r.cycle_time = 0.1;
  return r;
}

RobotModel differential() {
  RobotModel r = car();
  r.drive = Drive::Differential;
  r.max_turn = 2.0;  // rad/s
  return r;
}

AvoidObstaclesBehaviour::Options undamped() {
  AvoidObstaclesBehaviour::Options o;
  o.direction_time_constant = 0;
  o.dead_band = 0;
  o.heading_slowdown = 0;
  return o;
}

struct Run {
  bool reached = false;
  bool touched = false;
  int cycles = 0;
  int engaged_cycles = 0;
  double min_clearance = 0;
  double max_offset = 0;  // largest |y| of the path
  double max_turn = 0;    // largest |turn| commanded
  double oscillation = 0;
  std::vector<Command> commands;
};

// The vital layer's stack under the priority arbitrator: stop (optional, as in the real stack),
// avoid obstacles, move to target. The localizer is perfect, or absent without a target.
Run drive(const ToyWorld& world, const RobotModel& robot, const TPose2D& start,
          std::optional<TPoint2D> target, const AvoidObstaclesBehaviour::Options& options,
          bool with_stop, int max_cycles,
          const vital::MoveToTargetBehaviour::Options& to_target = {}) {
  ToyRobot bot(world, robot, start);
  vital::StopBehaviour stop({});
  AvoidObstaclesBehaviour avoid(options, robot);
  vital::MoveToTargetBehaviour move(to_target);
  const auto arbitrator = vital::Arbitrator::create(vital::FusionRule::Priority);
  vital::SteeringOscillation oscillation({});
  Run run;
  Command last;
  for (int c = 0; c < max_cycles; ++c) {
    const SensorFrame frame = bot.sense();
    std::optional<TPose2D> pose;
    if (target)
      pose = bot.pose();
    const vital::VitalContext context{robot, last, pose, target};
    std::vector<vital::Proposal> proposals;
    if (with_stop)
      proposals.push_back(stop.propose(frame, context));
    const vital::Proposal avoiding = avoid.propose(frame, context);
    run.engaged_cycles += avoiding.engaged;
    proposals.push_back(avoiding);
    proposals.push_back(move.propose(frame, context));
    last = arbitrator->arbitrate(proposals);
    run.commands.push_back(last);
    run.max_turn = std::max(run.max_turn, std::abs(last.turn));
    bot.step(last);
    oscillation.add(last.turn, bot.last_distance());
    run.max_offset = std::max(run.max_offset, std::abs(bot.pose().y));
    if (target && std::hypot(bot.pose().x - target->x, bot.pose().y - target->y) < 0.03) {
      run.reached = true;
      break;
    }
  }
  run.touched = bot.touched();
  run.cycles = bot.cycles();
  run.min_clearance = bot.min_clearance();
  run.oscillation = oscillation.per_metre();
  return run;
}

// A 10 cm box straddling the straight line from (0, 0) to the target at (1, 0), 1 cm to the
// left of it: a box dead centre is VFF's trap (the push has no side), which noise breaks on a
// real robot and nothing breaks in this noise-free world.
ToyWorld box_in_the_way() {
  ToyWorld w;
  w.add_box(0.45, -0.04, 0.55, 0.06);
  return w;
}

// 25 cm wide (the robot is 6 cm wide and turns on an 8.8 cm radius), 2 m long.
ToyWorld corridor(double half_width = 0.125) {
  ToyWorld w;
  w.add_wall({-0.3, half_width}, {1.7, half_width});
  w.add_wall({-0.3, -half_width}, {1.7, -half_width});
  return w;
}

// A wall across the way at x = 0.5 with a doorway `gap` wide centred on y = 0.
ToyWorld doorway(double gap) {
  ToyWorld w;
  w.add_wall({0.5, -1}, {0.5, -gap / 2});
  w.add_wall({0.5, gap / 2}, {0.5, 1});
  return w;
}

SensorFrame all_open(const RobotModel& robot) {
  SensorFrame f;
  for (const auto& m : robot.mounts)
    f.readings.push_back({m.sensor, m.beam, m.max_range});
  return f;
}

}  // namespace

TEST_CASE("avoid obstacles: nothing near, nothing to say, a wall close by engages it", "[vital]") {
  const RobotModel robot = car();
  AvoidObstaclesBehaviour avoid({}, robot);
  const vital::VitalContext context{robot, {0.1, 0}, TPose2D{0, 0, 0}, TPoint2D{1, 0}};
  for (int c = 0; c < 20; ++c)
    CHECK_FALSE(avoid.propose(all_open(robot), context).engaged);
  // A wall 60 cm ahead is seen but is no reason to take over from the move-to-target behaviour.
  ToyWorld far;
  far.add_wall({0.6, -1}, {0.6, 1});
  AvoidObstaclesBehaviour far_avoid({}, robot);
  SensorFrame frame;
  frame.readings = hycar::test::sonar_readings(far, robot, {0, 0, 0});
  for (int c = 0; c < 20; ++c)
    CHECK_FALSE(far_avoid.propose(frame, context).engaged);
  ToyWorld near;
  near.add_wall({0.12, -1}, {0.12, 1});  // 8 cm from the front: inside slow_gap
  AvoidObstaclesBehaviour near_avoid({}, robot);
  frame.readings = hycar::test::sonar_readings(near, robot, {0, 0, 0});
  const auto p = near_avoid.propose(frame, context);
  REQUIRE(p.engaged);
  CHECK_FALSE(p.veto);
  CHECK(p.command.speed < 0.1);  // it slows for the wall
}

TEST_CASE("avoid obstacles: a person-sized robot feels a wall within its engage distance",
          "[vital]") {
  // 45 x 38 cm, differential, 16 sonars of 30 degrees on a 19 cm ring reading 0.1-3 m.
  RobotModel robot = differential();
  robot.length = 0.45;
  robot.width = 0.38;
  robot.wheelbase = 0.33;
  for (auto& m : robot.mounts) {
    m.x = 0.19 * std::cos(m.theta);
    m.y = 0.19 * std::sin(m.theta);
    m.min_range = 0.1;
    m.max_range = 3.0;
  }
  // The car's window, 25 cm round its centre, held nothing beyond the front of this footprint.
  CHECK(AvoidObstaclesBehaviour::window_radius({}, car()) == Approx(0.25));
  CHECK(AvoidObstaclesBehaviour::window_radius({}, robot) == Approx(0.295 + 0.20).margin(1e-3));
  const vital::VitalContext context{robot, {0.1, 0}, TPose2D{0, 0, 0}, TPoint2D{3, 0}};
  const auto engaged_by = [&](double wall_x) {
    ToyWorld w;
    w.add_wall({wall_x, -2}, {wall_x, 2});
    SensorFrame frame;
    frame.readings = hycar::test::sonar_readings(w, robot, {0, 0, 0});
    AvoidObstaclesBehaviour avoid({}, robot);
    bool engaged = false;
    for (int c = 0; c < 5; ++c)
      engaged = avoid.propose(frame, context).engaged;
    return engaged;
  };
  CHECK(engaged_by(0.225 + 0.10));        // 10 cm from the front: inside engage_distance
  CHECK_FALSE(engaged_by(0.225 + 0.60));  // seen, but no reason to take over
}

TEST_CASE("avoid obstacles: the same frames give the same commands", "[vital]") {
  const auto a = drive(box_in_the_way(), car(), {0, 0, 0}, TPoint2D{1, 0}, {}, true, 400);
  const auto b = drive(box_in_the_way(), car(), {0, 0, 0}, TPoint2D{1, 0}, {}, true, 400);
  REQUIRE(a.commands.size() == b.commands.size());
  for (std::size_t i = 0; i < a.commands.size(); ++i) {
    CHECK(a.commands[i].speed == b.commands[i].speed);
    CHECK(a.commands[i].turn == b.commands[i].turn);
  }
}

TEST_CASE("avoid obstacles: VFF takes a car-like robot round a box to its target", "[vital]") {
  const RobotModel robot = car();
  for (const bool with_stop : {false, true}) {
    CAPTURE(with_stop);
    const Run run = drive(box_in_the_way(), robot, {0, 0, 0}, TPoint2D{1, 0}, {}, with_stop, 400);
    CHECK(run.reached);
    CHECK_FALSE(run.touched);
    CHECK(run.min_clearance > 0.01);
    CHECK(run.cycles < 400);
    CHECK(run.engaged_cycles > 0);
    // Passing the 10 cm box takes the centre more than half the box and half the robot off
    // the line.
    CHECK(run.max_offset > 0.08);
    CHECK(run.max_turn <= robot.max_turn);
  }
  // The move-to-target behaviour alone drives into it.
  const ToyWorld world = box_in_the_way();
  ToyRobot blind(world, robot, {0, 0, 0});
  vital::MoveToTargetBehaviour move({});
  for (int c = 0; c < 100 && !blind.touched(); ++c)
    blind.step(move.propose({}, {robot, {}, blind.pose(), TPoint2D{1, 0}}).command);
  CHECK(blind.touched());
}

TEST_CASE("avoid obstacles: a differential robot goes round the box too", "[vital]") {
  const RobotModel robot = differential();
  const Run run = drive(box_in_the_way(), robot, {0, 0, 0}, TPoint2D{1, 0}, {}, true, 400);
  CHECK(run.reached);
  CHECK_FALSE(run.touched);
  CHECK(run.min_clearance > 0.01);
  CHECK(run.max_offset > 0.08);
  CHECK(run.max_turn <= robot.max_turn);
}

TEST_CASE("avoid obstacles: a car turns round in a 20 cm corridor where circling hits the walls",
          "[vital]") {
  // The target behind, the corridor 20 cm wide: circling at full lock sweeps 18 cm plus the
  // car's width; shunting forward and back turns it round within the walls.
  const RobotModel robot = car();
  const TPoint2D behind{-0.6, 0};
  const Run shunted = drive(corridor(0.10), robot, {0, 0, 0}, behind, {}, true, 1500);
  CHECK(shunted.reached);
  CHECK_FALSE(shunted.touched);
  AvoidObstaclesBehaviour::Options circling;
  circling.shunt_leg = 0;
  vital::MoveToTargetBehaviour::Options circling_to_target;
  circling_to_target.shunt_leg = 0;
  const Run circled =
      drive(corridor(0.10), robot, {0, 0, 0}, behind, circling, true, 1500, circling_to_target);
  CHECK((circled.touched || !circled.reached));
}

// The bound: under 5 sign changes per metre is at most one swing of the steering every 20 cm
// (2.5 robot lengths), a slow weave that the 25 cm corridor tolerates; undamped VFF in this
// corridor swings two to three times as often.
TEST_CASE("avoid obstacles: damped VFF runs a corridor without weaving", "[vital]") {
  for (const RobotModel& robot : {car(), differential()}) {
    CAPTURE(robot.drive == Drive::Ackermann);
    const TPose2D start{0, 0.03, 0.15};  // off the middle and heading for the left wall
    const Run damped = drive(corridor(), robot, start, TPoint2D{1.5, 0}, {}, true, 600);
    const Run free = drive(corridor(), robot, start, TPoint2D{1.5, 0}, undamped(), true, 600);
    CHECK(damped.reached);
    CHECK_FALSE(damped.touched);
    CHECK(damped.min_clearance > 0.03);
    // Not crawling: the 1.5 m at 0.1 m/s cruise take 150 cycles.
    CHECK(damped.cycles < 200);
    CHECK(damped.oscillation < 5.0);
    CHECK(damped.oscillation <= 0.5 * free.oscillation);
  }
}

TEST_CASE("avoid obstacles: a doorway is passed", "[vital]") {
  for (const RobotModel& robot : {car(), differential()}) {
    CAPTURE(robot.drive == Drive::Ackermann);
    for (const double gap : {0.15, 0.18}) {
      CAPTURE(gap);
      // 3 cm off the door's axis: driving straight on would leave 1.5 cm to the jamb.
      const Run run = drive(doorway(gap), robot, {0, 0.03, 0}, TPoint2D{1, 0}, {}, true, 400);
      CHECK(run.reached);
      CHECK_FALSE(run.touched);
      CHECK(run.engaged_cycles > 0);
    }
  }
}

TEST_CASE("avoid obstacles: without a target or an estimate it follows the free way", "[vital]") {
  // The localizer lost: no pose, no target. The grid runs on odometry alone and the forward
  // pull takes the robot down the corridor.
  const RobotModel robot = car();
  ToyWorld w = corridor();
  ToyRobot bot(w, robot, {0, 0.03, 0.15});
  AvoidObstaclesBehaviour avoid({}, robot);
  Command last;
  for (int c = 0; c < 100; ++c) {
    const auto p = avoid.propose(bot.sense(), {robot, last, std::nullopt, std::nullopt});
    REQUIRE(p.engaged);  // the walls are always near
    last = p.command;
    bot.step(last);
  }
  CHECK(bot.pose().x > 0.5);
  CHECK_FALSE(bot.touched());
}
