#include "hycar/vital/stop_behaviour.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hycar::vital {

std::vector<mrpt::math::TPoint2D> StopBehaviour::echoes(const SensorFrame& frame,
                                                        const RobotModel& robot) {
  std::vector<mrpt::math::TPoint2D> points;
  for (const RangeReading& r : frame.readings) {
    const SensorMount* m = robot.mount(r.sensor, r.beam);
    if (m == nullptr || !(r.range < m->max_range) || !std::isfinite(r.range))
      continue;  // nothing answered, or a reading the robot does not know
    // A cone's echo may come from anywhere across it: its axis and both edges are tested, so
    // that an obstacle seen at the edge of a side sonar still counts when it lies ahead.
    for (const double side : {-0.5, 0.0, 0.5}) {
      const double a = m->theta + side * m->aperture;
      points.push_back({m->x + r.range * std::cos(a), m->y + r.range * std::sin(a)});
    }
  }
  return points;
}

double StopBehaviour::nearest_gap(const std::vector<mrpt::math::TPoint2D>& echoes,
                                  const RobotModel& robot, bool ahead_of_robot) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& e : echoes) {
    const double along = ahead_of_robot ? e.x : -e.x;
    if (along <= 0 || std::abs(std::atan2(e.y, along)) > options_.sector_half_angle)
      continue;
    nearest = std::min(nearest, along - robot.length / 2);
  }
  return nearest;
}

Proposal StopBehaviour::propose(const SensorFrame& frame, const VitalContext& context) {
  Proposal halt;
  halt.engaged = true;
  halt.veto = true;
  if (frame.bumped)
    return halt;
  const auto points = echoes(frame, context.robot);
  const bool front = nearest_gap(points, context.robot, true) < options_.safety_distance;
  const bool back = nearest_gap(points, context.robot, false) < options_.safety_distance;
  if (options_.sweep_horizon > 0) {
    auto sweep = std::make_shared<const FootprintSweep>(
        context.robot, points, options_.sweep_margin, options_.sweep_horizon);
    if (!sweep->empty())
      halt.sweep = std::move(sweep);
  }
  if (!front && !back && !halt.sweep)
    return {};
  // Blocked one way only, the robot may still move the other way: backing off a wall is how it
  // gets clear of it.
  halt.vetoes = front && back ? Motion::Any
                : front       ? Motion::Forward
                : back        ? Motion::Reverse
                              : Motion::None;
  return halt;
}

}  // namespace hycar::vital
