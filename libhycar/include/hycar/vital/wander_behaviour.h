#pragma once

#include <cstdint>
#include <random>

#include "hycar/vital/behaviour.h"

namespace hycar::vital {

// Wander (paper §2.1.3, behaviour ii): exploration that keeps off the walls, used while the
// localizer is lost so that new readings keep arriving. It heads for the most open of the
// forward readings, biased towards a preferred direction that a seeded generator redraws every
// `change_cycles` cycles (so that it does not pace one corridor forever), and slows as the way
// ahead closes. The same seed and frames give the same commands.
class WanderBehaviour final : public Behaviour {
 public:
  struct Options {
    double cruise_speed = 0.08;  // m/s, capped at the robot's max_speed
    int change_cycles = 40;
    double slow_gap = 0.10;  // m ahead of the footprint below which it slows
    double turn_gain = 2.0;  // differential: rad/s per rad of heading error
  };

  WanderBehaviour(const Options& options, std::uint64_t seed) : options_(options), rng_(seed) {}
  BehaviourKind kind() const override { return BehaviourKind::Wander; }
  Proposal propose(const SensorFrame& frame, const VitalContext& context) override;

 private:
  Options options_;
  std::mt19937_64 rng_;
  int cycles_to_change_ = 0;
  double preferred_ = 0;  // rad, relative to the robot's heading
};

}  // namespace hycar::vital
