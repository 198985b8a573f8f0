#include "hycar/vital/go_back_behaviour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace hycar::vital {

bool GoBackBehaviour::boxed_in(const SensorFrame& frame, const RobotModel& robot) const {
  // Nearest obstacle gap per side of the robot: ahead, left and right (sectors of 60 degrees).
  constexpr double kNone = std::numeric_limits<double>::infinity();
  double gap[3] = {kNone, kNone, kNone};
  const double half_sector = std::numbers::pi / 6;
  for (const RangeReading& r : frame.readings) {
    const SensorMount* m = robot.mount(r.sensor, r.beam);
    if (m == nullptr || !(r.range < m->max_range))
      continue;
    const double x = m->x + r.range * std::cos(m->theta), y = m->y + r.range * std::sin(m->theta);
    const double angle = std::atan2(y, x);
    if (std::abs(angle) <= half_sector)
      gap[0] = std::min(gap[0], x - robot.length / 2);
    else if (std::abs(angle - std::numbers::pi / 2) <= half_sector)
      gap[1] = std::min(gap[1], y - robot.width / 2);
    else if (std::abs(angle + std::numbers::pi / 2) <= half_sector)
      gap[2] = std::min(gap[2], -y - robot.width / 2);
  }
  return gap[0] < options_.boxed_distance && gap[1] < options_.boxed_distance &&
         gap[2] < options_.boxed_distance;
}

Proposal GoBackBehaviour::propose(const SensorFrame& frame, const VitalContext& context) {
  const RobotModel& robot = context.robot;
  if (backing_ == 0) {
    // Told to drive forward, or wanting to while the stop behaviour holds the robot at a wall.
    if (std::max(context.last_command.speed, context.last_wanted.speed) > 0) {
      progress_.push_back(std::hypot(frame.odometry.dx, frame.odometry.dy));
      if (progress_.size() > static_cast<std::size_t>(options_.stall_cycles))
        progress_.pop_front();
    } else {
      progress_.clear();
    }
    const bool stalled =
        progress_.size() == static_cast<std::size_t>(options_.stall_cycles) &&
        std::accumulate(progress_.begin(), progress_.end(), 0.0) < options_.stall_distance;
    if (!stalled && !boxed_in(frame, robot))
      return {};
    backing_ = options_.back_cycles;
    progress_.clear();
    // Reversing with the wheels turned against the turn the robot was making swings the nose
    // further the same way: the second leg of a three-point turn. Held by the stop behaviour, the
    // command sent was a halt with straight wheels; the turn wanted is the one to continue, or
    // backing up would undo what the forward leg turned.
    const double turning =
        context.last_command.speed > 0 ? context.last_command.turn : context.last_wanted.turn;
    back_turn_ = robot.drive == Drive::Ackermann ? -std::copysign(robot.max_turn, turning) : 0.0;
  }
  --backing_;
  Proposal p;
  p.engaged = true;
  p.command = {-options_.back_speed, back_turn_};
  return p;
}

}  // namespace hycar::vital
