#include "hycar/vital/move_to_target_behaviour.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hycar::vital {

Proposal MoveToTargetBehaviour::propose(const SensorFrame& frame, const VitalContext& context) {
  if (!context.pose || !context.target) {
    shunt_.reset();
    return {};
  }
  const auto& pose = *context.pose;
  const double dx = context.target->x - pose.x, dy = context.target->y - pose.y;
  const double distance = std::hypot(dx, dy);
  if (distance <= options_.arrive_distance) {
    shunt_.reset();
    return {};
  }
  const double bearing = std::remainder(std::atan2(dy, dx) - pose.phi, 2 * std::numbers::pi);
  const RobotModel& robot = context.robot;
  const double cruise = std::min(options_.cruise_speed, robot.max_speed);
  const double near = std::clamp(distance / options_.slow_distance, 0.0, 1.0);
  const double speed = cruise * (0.25 + 0.75 * near);

  Proposal p;
  p.engaged = true;
  if (robot.drive == Drive::Differential) {
    p.command.turn = std::clamp(options_.turn_gain * bearing, -robot.max_turn, robot.max_turn);
    // Turn on the spot towards a target behind; ahead, slow in proportion to the misalignment.
    p.command.speed = std::abs(bearing) >= std::numbers::pi / 2 ? 0.0 : speed * std::cos(bearing);
  } else if (shunt_.needed(bearing)) {
    p.command = shunt_.command(bearing, speed, robot, frame.odometry);
  } else {
    shunt_.reset();
    // Pure pursuit: the arc from the rear axle through the target has curvature
    // 2 sin(bearing) / distance; behind the robot that arc does not exist, so full lock.
    const double steer = std::abs(bearing) >= std::numbers::pi / 2
                             ? std::copysign(robot.max_turn, bearing)
                             : std::atan(robot.wheelbase * 2 * std::sin(bearing) / distance);
    p.command.turn = std::clamp(steer, -robot.max_turn, robot.max_turn);
    p.command.speed = speed;
  }
  return p;
}

}  // namespace hycar::vital
