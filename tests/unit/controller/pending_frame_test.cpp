// The frames a free-running module missed, folded into one: each increment counted once.
#include <catch2/catch.hpp>

#include <mrpt/poses/CPose2D.h>

#include "hycar/controller/pending_frame.h"

using hycar::SensorFrame;
using hycar::controller::PendingFrame;

namespace {

SensorFrame odometry_frame(std::uint64_t cycle, hycar::Odometry odometry, bool bumped = false) {
  SensorFrame f;
  f.cycle = cycle;
  f.time = 0.1 * static_cast<double>(cycle);
  f.odometry = odometry;
  f.readings = {{0, 0, static_cast<double>(cycle)}};
  f.bumped = bumped;
  return f;
}

}  // namespace

TEST_CASE("pending frame: the newest readings, the composed odometry of every frame",
          "[controller]") {
  PendingFrame pending;
  CHECK(pending.empty());
  mrpt::poses::CPose2D expected;
  for (std::uint64_t c = 1; c <= 5; ++c) {
    const hycar::Odometry o{0.01 * static_cast<double>(c), 0.002, 0.05 * static_cast<double>(c)};
    pending.add(odometry_frame(c, o, c == 2));
    expected += mrpt::poses::CPose2D(o.dx, o.dy, o.dtheta);
  }
  REQUIRE_FALSE(pending.empty());
  const SensorFrame f = pending.take();
  CHECK(pending.empty());
  CHECK(f.cycle == 5);
  CHECK(f.time == 0.1 * 5);
  REQUIRE(f.readings.size() == 1);
  CHECK(f.readings[0].range == 5);
  CHECK(f.bumped);  // frame 2's bump is not lost
  CHECK(f.odometry.dx == Approx(expected.x()).margin(1e-15));
  CHECK(f.odometry.dy == Approx(expected.y()).margin(1e-15));
  CHECK(f.odometry.dtheta == Approx(expected.phi()).margin(1e-15));
  // Taken once: the next frame starts afresh.
  pending.add(odometry_frame(6, {0.5, 0, 0}));
  const SensorFrame g = pending.take();
  CHECK(g.odometry.dx == 0.5);
  CHECK_FALSE(g.bumped);
}

TEST_CASE("pending frame: straight increments add up exactly", "[controller]") {
  PendingFrame pending;
  for (std::uint64_t c = 1; c <= 100; ++c)
    pending.add(odometry_frame(c, {1.0 / 64, 0, 0}));
  const SensorFrame f = pending.take();
  CHECK(f.odometry.dx == 100.0 / 64);
  CHECK(f.odometry.dy == 0);
  CHECK(f.odometry.dtheta == 0);
}
