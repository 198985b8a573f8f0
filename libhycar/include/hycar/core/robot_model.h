#pragma once

#include <vector>

namespace hycar {

enum class Drive { Ackermann, Differential };

// One range-sensor beam as mounted on the robot (robot frame: x forward, y left; m, rad).
struct SensorMount {
  int sensor = 0;
  int beam = 0;
  double x = 0, y = 0, theta = 0;
  double aperture = 0;  // cone width; 0 for a beam
  double min_range = 0, max_range = 0;
};

// The robot as HyCAR's layers see it: drive, footprint, limits and where its range sensors look.
struct RobotModel {
  Drive drive = Drive::Ackermann;
  double length = 0, width = 0;  // footprint
  double wheelbase = 0;          // Ackermann: axle distance; differential: wheel separation
  double max_speed = 0;          // m/s
  // m/s^2; 1 for a host of ABI version 5 or older, which does not say (the simulator's default)
  double max_acceleration = 1.0;
  double max_turn = 0;    // rad of steering (Ackermann) or rad/s (differential)
  double cycle_time = 0;  // s
  std::vector<SensorMount> mounts;

  // The mount of a reading, or null when the robot has no such sensor beam.
  const SensorMount* mount(int sensor, int beam) const {
    for (const auto& m : mounts) {
      if (m.sensor == sensor && m.beam == beam)
        return &m;
    }
    return nullptr;
  }
};

}  // namespace hycar
