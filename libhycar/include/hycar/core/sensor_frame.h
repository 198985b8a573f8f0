#pragma once

#include <cstdint>
#include <vector>

namespace hycar {

// Encoder odometry since the previous frame, in the previous robot frame (m, m, rad).
struct Odometry {
  double dx = 0, dy = 0, dtheta = 0;
};

// One range reading: which sensor, which of its beams (0 for a single-beam sensor), and the
// range in m (the sensor's max range when nothing answered).
struct RangeReading {
  int sensor = 0;
  int beam = 0;
  double range = 0;
};

// What the robot's sensors give the controller in one cycle (the paper's Get_Sensors), in
// HyCAR's own terms: the SR3_* structs of the controller ABI are converted at the boundary and
// go no further.
struct SensorFrame {
  std::uint64_t cycle = 0;
  double time = 0;  // s
  Odometry odometry;
  std::vector<RangeReading> readings;
  bool bumped = false;  // the robot touched something since the previous frame
};

}  // namespace hycar
