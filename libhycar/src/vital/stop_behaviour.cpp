#include "hycar/vital/stop_behaviour.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hycar::vital {

Proposal StopBehaviour::propose(const SensorFrame& frame, const VitalContext& context) {
  Proposal halt;
  halt.engaged = true;
  halt.veto = true;
  if (frame.bumped)
    return halt;
  const bool forward = context.last_command.speed >= 0;
  const double half_length = context.robot.length / 2;
  double nearest = std::numeric_limits<double>::infinity();
  for (const RangeReading& r : frame.readings) {
    const SensorMount* m = context.robot.mount(r.sensor, r.beam);
    if (m == nullptr || !(r.range < m->max_range) || !std::isfinite(r.range))
      continue;  // nothing answered, or a reading the robot does not know
    // A cone's echo may come from anywhere across it: its axis and both edges are tested, so
    // that an obstacle seen at the edge of a side sonar still counts when it lies ahead.
    for (const double side : {-0.5, 0.0, 0.5}) {
      const double a = m->theta + side * m->aperture;
      const double x = m->x + r.range * std::cos(a), y = m->y + r.range * std::sin(a);
      const double ahead = forward ? x : -x;
      if (ahead <= 0 || std::abs(std::atan2(y, ahead)) > options_.sector_half_angle)
        continue;
      nearest = std::min(nearest, ahead - half_length);
    }
  }
  if (nearest < options_.safety_distance)
    return halt;
  return {};
}

}  // namespace hycar::vital
