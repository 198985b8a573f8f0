#include "hycar/vital/shunt_turn.h"

#include <cmath>
#include <numbers>

namespace hycar::vital {

bool ShuntTurn::needed(double bearing) const {
  const double from = active_ ? std::numbers::pi / 3 : std::numbers::pi / 2;
  return leg_length_ > 0 && std::abs(bearing) >= from;
}

Command ShuntTurn::command(double bearing, double speed, const RobotModel& robot,
                           const Odometry& odometry) {
  const double step = std::hypot(odometry.dx, odometry.dy);
  if (!active_) {
    active_ = true;
    reversing_ = true;
    side_ = bearing < 0 ? -1 : 1;
    travelled_ = 0;
    still_cycles_ = 0;
  } else {
    travelled_ += step;
    still_cycles_ = step > 0 ? 0 : still_cycles_ + 1;
    if (travelled_ >= leg_length_ || still_cycles_ >= 2) {
      reversing_ = !reversing_;
      travelled_ = 0;
      still_cycles_ = 0;
    }
  }
  // Reversing, the heading turns against the wheels.
  return reversing_ ? Command{-speed, -side_ * robot.max_turn}
                    : Command{speed, side_ * robot.max_turn};
}

}  // namespace hycar::vital
