#include <catch2/catch.hpp>

#include <vector>

#include "hycar/abi/abi_frame.h"

TEST_CASE("ABI frames: every field and reading reaches HyCAR's frame, copied", "[abi]") {
  std::vector<SR3_Reading> readings = {{3, 0, 0.42}, {7, 2, 1.5}};
  SR3_SensorFrame abi{};
  abi.cycle = 12;
  abi.time = 1.2;
  abi.odom_dx = 0.01;
  abi.odom_dy = -0.002;
  abi.odom_dtheta = 0.03;
  abi.reading_count = 2;
  abi.readings = readings.data();
  abi.bumped = 1;
  const hycar::SensorFrame frame = hycar::abi::frame_from_abi(abi);
  readings[0].range = -1;  // the host's buffer changes after the call
  CHECK(frame.cycle == 12);
  CHECK(frame.time == 1.2);
  CHECK(frame.odometry.dx == 0.01);
  CHECK(frame.odometry.dy == -0.002);
  CHECK(frame.odometry.dtheta == 0.03);
  CHECK(frame.bumped);
  REQUIRE(frame.readings.size() == 2);
  CHECK(frame.readings[0].sensor == 3);
  CHECK(frame.readings[0].range == 0.42);
  CHECK(frame.readings[1].sensor == 7);
  CHECK(frame.readings[1].beam == 2);
  CHECK(frame.readings[1].range == 1.5);

  abi.reading_count = 0;
  abi.readings = nullptr;
  abi.bumped = 0;
  const hycar::SensorFrame empty = hycar::abi::frame_from_abi(abi);
  CHECK(empty.readings.empty());
  CHECK_FALSE(empty.bumped);
}
