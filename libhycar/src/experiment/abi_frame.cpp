#include "hycar/experiment/abi_frame.h"

namespace hycar::experiment {

SensorFrame frame_from_abi(const SR3_SensorFrame& frame) {
  SensorFrame out;
  out.cycle = frame.cycle;
  out.time = frame.time;
  out.odometry = {frame.odom_dx, frame.odom_dy, frame.odom_dtheta};
  out.readings.reserve(static_cast<std::size_t>(frame.reading_count > 0 ? frame.reading_count : 0));
  for (int i = 0; i < frame.reading_count; ++i) {
    const SR3_Reading& r = frame.readings[i];
    out.readings.push_back({r.sensor_id, r.beam, r.range});
  }
  out.bumped = frame.bumped != 0;
  return out;
}

}  // namespace hycar::experiment
