#pragma once

#include "hycar/vital/behaviour.h"

namespace hycar::vital {

// Move to the near target (paper §2.1.3, behaviour iv): steers from the localizer's estimate to
// the functional layer's current waypoint. A differential robot turns at a rate proportional to
// the bearing and turns on the spot when the target is behind it; an Ackermann robot follows the
// pure-pursuit arc through the target, at full lock when the target is behind. Both slow down
// within `slow_distance` and stop engaging within `arrive_distance`. Without an estimate or a
// target it has nothing to propose. A target inside a car-like robot's turning circle cannot be
// reached driving forward; it circles it, and backing up is the go-back behaviour's job.
class MoveToTargetBehaviour final : public Behaviour {
 public:
  struct Options {
    double cruise_speed = 0.1;      // m/s, capped at the robot's max_speed
    double slow_distance = 0.15;    // m: speed falls linearly to a quarter of cruise at the target
    double arrive_distance = 0.02;  // m
    double turn_gain = 2.0;         // differential: rad/s of turn per rad of bearing
  };

  explicit MoveToTargetBehaviour(const Options& options) : options_(options) {}
  BehaviourKind kind() const override { return BehaviourKind::MoveToTarget; }
  Proposal propose(const SensorFrame& frame, const VitalContext& context) override;

 private:
  Options options_;
};

}  // namespace hycar::vital
