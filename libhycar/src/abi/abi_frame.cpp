#include "hycar/abi/abi_frame.h"

namespace hycar::abi {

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

std::vector<SensorMount> mounts_from_abi(const SR3_SensorInfo* sensors, int count) {
  std::vector<SensorMount> mounts;
  for (int i = 0; i < count; ++i) {
    const SR3_SensorInfo& s = sensors[i];
    const bool laser = s.kind == SR3_LASER;
    const int beams = laser && s.beams > 1 ? s.beams : 1;
    for (int b = 0; b < beams; ++b) {
      double theta = s.theta;
      if (laser && beams > 1)
        theta = s.theta - s.aperture / 2 + s.aperture * b / (beams - 1);
      mounts.push_back({s.id, b, s.x, s.y, theta, s.kind == SR3_SONAR ? s.aperture : 0.0,
                        s.min_range, s.max_range});
    }
  }
  return mounts;
}

RobotModel robot_from_abi(const SR3_RobotInfo& robot) {
  RobotModel out;
  out.drive = robot.kinematics == SR3_ACKERMANN ? Drive::Ackermann : Drive::Differential;
  out.length = robot.length;
  out.width = robot.width;
  out.wheelbase = robot.wheelbase;
  out.max_speed = robot.max_speed;
  // A host older than version 6 has no such field in its struct.
  if (robot.api_version >= 6)
    out.max_acceleration = robot.max_acceleration;
  out.max_turn = robot.max_turn;
  out.cycle_time = robot.cycle_time;
  out.mounts = mounts_from_abi(robot.sensors, robot.sensor_count);
  return out;
}

}  // namespace hycar::abi
