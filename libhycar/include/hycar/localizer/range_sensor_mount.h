#pragma once

namespace hycar::localizer {

// A range sensor as the localizer knows it: where it sits on the robot and what it can see.
// One laser beam is one mount with aperture 0.
struct RangeSensorMount {
  int id = 0;
  double x = 0, y = 0, theta = 0;  // in the robot frame: m, m, rad
  double aperture = 0;             // full cone width, rad; 0 for a beam
  double min_range = 0, max_range = 1;
};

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
