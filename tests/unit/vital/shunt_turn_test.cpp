#include <catch2/catch.hpp>

#include "hycar/vital/shunt_turn.h"

using namespace hycar;
using vital::ShuntTurn;

namespace {

RobotModel ackermann_car() {
  RobotModel r;
  r.drive = Drive::Ackermann;
  r.max_turn = 0.6;
  return r;
}

}  // namespace

TEST_CASE("shunt turn: needed from 90 degrees off, kept down to 60, never when off", "[vital]") {
  ShuntTurn shunt(0.04);
  CHECK_FALSE(shunt.needed(1.4));
  CHECK(shunt.needed(-1.6));
  shunt.command(-1.6, 0.05, ackermann_car(), {});
  CHECK(shunt.needed(1.2));  // shunting: kept beyond 60 degrees
  CHECK_FALSE(shunt.needed(1.0));
  shunt.reset();
  CHECK_FALSE(shunt.needed(1.2));
  CHECK_FALSE(ShuntTurn(0).needed(3.0));
}

TEST_CASE("shunt turn: legs alternate after their length, both turning the same way", "[vital]") {
  ShuntTurn shunt(0.04);
  const RobotModel robot = ackermann_car();
  // The target on the left: reversing with the wheels to the right, then forward to the left.
  Command c = shunt.command(2.5, 0.05, robot, {});
  CHECK(c.speed == Approx(-0.05));
  CHECK(c.turn == Approx(-0.6));
  const Odometry step{-0.01, 0, 0};
  for (int i = 0; i < 3; ++i) {
    c = shunt.command(2.5, 0.05, robot, step);
    CHECK(c.speed < 0);
  }
  c = shunt.command(2.5, 0.05, robot, step);  // 4 cm reversed
  CHECK(c.speed == Approx(0.05));
  CHECK(c.turn == Approx(0.6));
  // The side is kept although the target now lies just across the robot's tail.
  c = shunt.command(-3.1, 0.05, robot, {0.01, 0, 0});
  CHECK(c.turn == Approx(0.6));
}

TEST_CASE("shunt turn: a leg held still for two cycles gives way to the other", "[vital]") {
  ShuntTurn shunt(0.04);
  const RobotModel robot = ackermann_car();
  CHECK(shunt.command(-2.0, 0.05, robot, {}).speed < 0);
  CHECK(shunt.command(-2.0, 0.05, robot, {}).speed < 0);   // one cycle without motion
  const Command c = shunt.command(-2.0, 0.05, robot, {});  // a veto holds it: forward instead
  CHECK(c.speed > 0);
  CHECK(c.turn == Approx(-0.6));
}
