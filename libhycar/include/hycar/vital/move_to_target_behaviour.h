#pragma once

#include "hycar/vital/behaviour.h"
#include "hycar/vital/shunt_turn.h"

namespace hycar::vital {

// Move to the near target (paper §2.1.3, behaviour iv): steers from the localizer's estimate to
// the functional layer's current waypoint. A differential robot turns at a rate proportional to
// the bearing and turns on the spot when the target is behind it; an Ackermann robot follows the
// pure-pursuit arc through the target. With the target behind it, an Ackermann robot turns round
// where it stands by shunting (ShuntTurn) until the target is within 60 degrees of its heading,
// or circles at full lock when `shunt_leg` is 0. Both slow down within `slow_distance` and stop
// engaging within `arrive_distance`. Without an estimate or a target it has nothing to propose.
class MoveToTargetBehaviour final : public Behaviour {
 public:
  struct Options {
    double cruise_speed = 0.1;      // m/s, capped at the robot's max_speed
    double slow_distance = 0.15;    // m: speed falls linearly to a quarter of cruise at the target
    double arrive_distance = 0.02;  // m
    double turn_gain = 2.0;         // differential: rad/s of turn per rad of bearing
    double shunt_leg = 0.04;        // m, Ackermann: length of a leg turning round (0: circle)
  };

  explicit MoveToTargetBehaviour(const Options& options)
      : options_(options), shunt_(options.shunt_leg) {}
  BehaviourKind kind() const override { return BehaviourKind::MoveToTarget; }
  Proposal propose(const SensorFrame& frame, const VitalContext& context) override;

 private:
  Options options_;
  ShuntTurn shunt_;
};

}  // namespace hycar::vital
