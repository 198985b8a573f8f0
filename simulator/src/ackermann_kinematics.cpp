#include "simrob3d/ackermann_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace simrob3d {

double AckermannKinematics::min_turn_radius() const {
  return spec_.wheelbase / std::tan(spec_.max_turn);
}

Motion AckermannKinematics::advance(const SR3_Command& command, double dt, std::mt19937_64& rng) {
  speed_ = executed_speed(command.speed, speed_, dt, rng);
  // The linkage has a mechanical stop at max_turn: noise moves the wheels short of it, never
  // past, which also keeps tan() finite.
  steering_ = std::clamp(executed_turn(command.turn, rng), -spec_.max_turn, spec_.max_turn);
  // Slip shortens or stretches the arc; the curvature is the linkage's and stays.
  const double distance = speed_ * dt * slip_factor(rng);
  return arc_motion(distance, distance * std::tan(steering_) / spec_.wheelbase);
}

Motion AckermannKinematics::odometry(const Motion& truth, std::mt19937_64& rng) const {
  if (spec_.encoder_noise == 0)
    return truth;  // the same increments recombined, without the round-off of doing so
  const double distance = arc_length(truth);
  // The angle that bends the rear axle along this arc; standing still, any angle reads as none.
  const double steering =
      distance == 0 ? 0.0 : std::atan(truth.dtheta * spec_.wheelbase / distance);
  const double measured_distance = perturbed(distance, spec_.encoder_noise, rng);
  // A reading can stray past the stop, but the bicycle model is only defined short of pi/2.
  const double limit = std::nextafter(std::numbers::pi / 2, 0.0);
  const double measured_steering =
      std::clamp(perturbed(steering, spec_.encoder_noise, rng), -limit, limit);
  return arc_motion(measured_distance,
                    measured_distance * std::tan(measured_steering) / spec_.wheelbase);
}

}  // namespace simrob3d
