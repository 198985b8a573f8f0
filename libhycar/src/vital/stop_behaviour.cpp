#include "hycar/vital/stop_behaviour.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hycar::vital {

double StopBehaviour::nearest_gap(const SensorFrame& frame, const RobotModel& robot,
                                  bool ahead_of_robot) const {
  const double half_length = robot.length / 2;
  double nearest = std::numeric_limits<double>::infinity();
  for (const RangeReading& r : frame.readings) {
    const SensorMount* m = robot.mount(r.sensor, r.beam);
    if (m == nullptr || !(r.range < m->max_range) || !std::isfinite(r.range))
      continue;  // nothing answered, or a reading the robot does not know
    // A cone's echo may come from anywhere across it: its axis and both edges are tested, so
    // that an obstacle seen at the edge of a side sonar still counts when it lies ahead.
    for (const double side : {-0.5, 0.0, 0.5}) {
      const double a = m->theta + side * m->aperture;
      const double x = m->x + r.range * std::cos(a), y = m->y + r.range * std::sin(a);
      const double along = ahead_of_robot ? x : -x;
      if (along <= 0 || std::abs(std::atan2(y, along)) > options_.sector_half_angle)
        continue;
      nearest = std::min(nearest, along - half_length);
    }
  }
  return nearest;
}

Proposal StopBehaviour::propose(const SensorFrame& frame, const VitalContext& context) {
  Proposal halt;
  halt.engaged = true;
  halt.veto = true;
  if (frame.bumped)
    return halt;
  const bool front = nearest_gap(frame, context.robot, true) < options_.safety_distance;
  const bool back = nearest_gap(frame, context.robot, false) < options_.safety_distance;
  if (!front && !back)
    return {};
  // Blocked one way only, the robot may still move the other way: backing off a wall is how it
  // gets clear of it.
  halt.vetoes = front && back ? Motion::Any : (front ? Motion::Forward : Motion::Reverse);
  return halt;
}

}  // namespace hycar::vital
