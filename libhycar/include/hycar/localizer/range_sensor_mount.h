#pragma once

#include <vector>

#include "hycar/core/robot_model.h"

namespace hycar::localizer {

// A range sensor as the localizer knows it: where it sits on the robot and what it can see.
// One laser beam is one mount with aperture 0.
struct RangeSensorMount {
  int id = 0;
  double x = 0, y = 0, theta = 0;  // in the robot frame: m, m, rad
  double aperture = 0;             // full cone width, rad; 0 for a beam
  double min_range = 0, max_range = 1;
};

// The localizer's mounts of a robot: one per RobotModel mount, numbered as the robot's, so that a
// filtered reading's sensor id indexes RobotModel::mounts.
inline std::vector<RangeSensorMount> mounts_of(const RobotModel& robot) {
  std::vector<RangeSensorMount> mounts;
  for (std::size_t i = 0; i < robot.mounts.size(); ++i) {
    const SensorMount& m = robot.mounts[i];
    mounts.push_back(
        {static_cast<int>(i), m.x, m.y, m.theta, m.aperture, m.min_range, m.max_range});
  }
  return mounts;
}

// Mounts of one kind see alike and can share an expected-range oracle and a beam model.
inline bool same_kind(const RangeSensorMount& a, const RangeSensorMount& b) {
  return a.aperture == b.aperture && a.min_range == b.min_range && a.max_range == b.max_range;
}

// One reading of one mount; max_range when nothing answered.
struct RangeReading {
  int sensor_id = 0;
  double range = 0;
};

}  // namespace hycar::localizer
