#pragma once

#include "hycar/vital/behaviour.h"

namespace hycar::vital {

// Stop (paper §2.1.3, behaviour i): halts the robot when a reading in its direction of travel is
// closer than `safety_distance` to the robot's outline, or when it has bumped into something. It
// vetoes every other behaviour while engaged.
class StopBehaviour final : public Behaviour {
 public:
  struct Options {
    double safety_distance = 0.03;  // m, from the footprint's edge
    // Half-width of the sector ahead (or behind, when reversing) whose readings count, rad.
    double sector_half_angle = 0.6;
  };

  explicit StopBehaviour(const Options& options) : options_(options) {}
  BehaviourKind kind() const override { return BehaviourKind::Stop; }
  Proposal propose(const SensorFrame& frame, const VitalContext& context) override;

 private:
  Options options_;
};

}  // namespace hycar::vital
