// Odometry increments composed as SE(2) transforms, against MRPT's CPose2D.
#include <catch2/catch.hpp>

#include <mrpt/poses/CPose2D.h>

#include "hycar/core/odometry.h"

using hycar::Odometry;

TEST_CASE("odometry: composition follows the robot's turn, as CPose2D's does", "[core]") {
  const Odometry a{0.10, 0.02, 0.5}, b{0.05, -0.01, -0.2};
  const Odometry ab = hycar::compose(a, b);
  const mrpt::poses::CPose2D ref =
      mrpt::poses::CPose2D(a.dx, a.dy, a.dtheta) + mrpt::poses::CPose2D(b.dx, b.dy, b.dtheta);
  CHECK(ab.dx == Approx(ref.x()).margin(1e-15));
  CHECK(ab.dy == Approx(ref.y()).margin(1e-15));
  CHECK(ab.dtheta == Approx(ref.phi()).margin(1e-15));
  // Straight on, increments simply add.
  const Odometry straight = hycar::compose({0.25, 0, 0}, {0.125, 0, 0});
  CHECK(straight.dx == 0.375);
  CHECK(straight.dy == 0);
  CHECK(straight.dtheta == 0);
}

TEST_CASE("odometry: between undoes composition", "[core]") {
  const Odometry from{1.0, 2.0, 3.0}, step{0.07, 0.01, 0.4};
  const Odometry to = hycar::compose(from, step);
  const Odometry back = hycar::between(from, to);
  CHECK(back.dx == Approx(step.dx).margin(1e-12));
  CHECK(back.dy == Approx(step.dy).margin(1e-12));
  CHECK(back.dtheta == Approx(step.dtheta).margin(1e-12));
  const Odometry none = hycar::between(to, to);
  CHECK(none.dx == Approx(0).margin(1e-15));
  CHECK(none.dtheta == Approx(0).margin(1e-15));
}
