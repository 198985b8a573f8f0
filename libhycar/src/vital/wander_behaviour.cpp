#include "hycar/vital/wander_behaviour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hycar::vital {

Proposal WanderBehaviour::propose(const SensorFrame& frame, const VitalContext& context) {
  const RobotModel& robot = context.robot;
  if (cycles_to_change_-- <= 0) {
    // Drawn through the generator's raw output so that the sequence is the same with every
    // standard library.
    preferred_ = (static_cast<double>(rng_() >> 11) * 0x1.0p-53 - 0.5) * std::numbers::pi;
    cycles_to_change_ = options_.change_cycles - 1;
  }
  double best_score = -std::numeric_limits<double>::infinity();
  double best_angle = 0;
  double front_gap = std::numeric_limits<double>::infinity();
  for (const RangeReading& r : frame.readings) {
    const SensorMount* m = robot.mount(r.sensor, r.beam);
    if (m == nullptr || !std::isfinite(r.range))
      continue;
    const double angle = std::remainder(m->theta, 2 * std::numbers::pi);
    if (std::abs(angle) > std::numbers::pi / 2)
      continue;  // only the way forward
    const double range = std::min(r.range, m->max_range);
    // Openness, biased towards the preferred direction; ties to the reading listed first.
    const double score = range * (1.5 + std::cos(angle - preferred_));
    if (score > best_score) {
      best_score = score;
      best_angle = angle;
    }
    if (std::abs(angle) <= std::numbers::pi / 6 && r.range < m->max_range)
      front_gap = std::min(front_gap, m->x + range * std::cos(m->theta) - robot.length / 2);
  }
  const double cruise = std::min(options_.cruise_speed, robot.max_speed);
  const double open = std::clamp(front_gap / options_.slow_gap, 0.2, 1.0);
  Proposal p;
  p.engaged = true;
  p.command.speed = cruise * open;
  p.command.turn =
      robot.drive == Drive::Differential
          ? std::clamp(options_.turn_gain * best_angle, -robot.max_turn, robot.max_turn)
          : std::clamp(best_angle, -robot.max_turn, robot.max_turn);
  return p;
}

}  // namespace hycar::vital
