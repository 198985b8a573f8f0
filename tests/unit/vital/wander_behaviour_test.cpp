#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "hycar/vital/wander_behaviour.h"
#include "support/ring_robot.h"

using namespace hycar;
using vital::VitalContext;
using vital::WanderBehaviour;

namespace {

// Readings from a function of each sonar's direction.
template <class F>
SensorFrame readings(F range_at) {
  SensorFrame f;
  for (int i = 0; i < 16; ++i)
    f.readings.push_back({i, 0, range_at(2 * std::numbers::pi * i / 16)});
  return f;
}

}  // namespace

TEST_CASE("wander: heads for the open side and slows when the way ahead closes", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  // A wall ahead and on the right, open to the left.
  const SensorFrame corner = readings([](double a) {
    const double s = std::sin(a);
    return s > 0.3 ? 1.0 : 0.05;
  });
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    WanderBehaviour wander({}, seed);
    const auto p = wander.propose(corner, {robot, {}, {}, {}});
    REQUIRE(p.engaged);
    CHECK(p.command.turn > 0);
    CHECK(p.command.speed < 0.08);
  }
  WanderBehaviour wander({}, 1);
  const auto open = wander.propose(readings([](double) { return 1.0; }), {robot, {}, {}, {}});
  CHECK(open.command.speed == Approx(0.08));
}

TEST_CASE("wander: the same seed gives the same commands, other seeds other ones", "[vital]") {
  const RobotModel robot = hycar::test::ring_robot();
  const SensorFrame open = readings([](double) { return 1.0; });
  const auto run = [&](std::uint64_t seed) {
    WanderBehaviour wander({.change_cycles = 5}, seed);
    std::vector<double> turns;
    for (int c = 0; c < 100; ++c)
      turns.push_back(wander.propose(open, {robot, {}, {}, {}}).command.turn);
    return turns;
  };
  CHECK(run(3) == run(3));
  CHECK(run(3) != run(4));
}
