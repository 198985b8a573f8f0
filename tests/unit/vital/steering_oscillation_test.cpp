#include <catch2/catch.hpp>

#include "hycar/vital/steering_oscillation.h"

using hycar::vital::SteeringOscillation;

TEST_CASE("steering oscillation: nothing to report before the robot moves", "[vital]") {
  SteeringOscillation o({});
  CHECK(o.per_metre() == 0.0);
  o.add(0.3, 0);
  o.add(-0.3, 0);
  CHECK(o.sign_changes() == 1);
  CHECK(o.per_metre() == 0.0);
}

TEST_CASE("steering oscillation: swings from side to side, per metre driven", "[vital]") {
  SteeringOscillation o({.dead_band = 0.05});
  for (int i = 0; i < 10; ++i)
    o.add(i % 2 == 0 ? 0.2 : -0.2, 0.1);
  CHECK(o.sign_changes() == 9);
  CHECK(o.distance() == Approx(1.0));
  CHECK(o.per_metre() == Approx(9.0));
}

TEST_CASE("steering oscillation: dithering inside the dead band is driving straight", "[vital]") {
  SteeringOscillation o({.dead_band = 0.05});
  for (const double turn : {0.2, 0.04, -0.04, 0.03, 0.2, -0.01, 0.0})
    o.add(turn, 0.1);
  CHECK(o.sign_changes() == 0);
  // A swing through the band counts once however long it lingers there.
  for (const double turn : {0.0, 0.0, -0.2})
    o.add(turn, 0.1);
  CHECK(o.sign_changes() == 1);
}

TEST_CASE("steering oscillation: reversing counts its distance too", "[vital]") {
  SteeringOscillation o({});
  o.add(0.3, -0.25);
  o.add(-0.3, 0.25);
  CHECK(o.distance() == Approx(0.5));
  CHECK(o.per_metre() == Approx(2.0));
}
