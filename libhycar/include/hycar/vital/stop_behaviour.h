#pragma once

#include "hycar/vital/behaviour.h"

namespace hycar::vital {

// Stop (paper §2.1.3, behaviour i): halts the robot before it drives into a reading closer than
// `safety_distance` to its outline, ahead or behind, and whatever it does when it has bumped into
// something. Its veto forbids the blocked direction only, so a robot at a wall can still reverse.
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
  // Distance from the footprint's front (or back) edge to the nearest echo in the sector there.
  double nearest_gap(const SensorFrame& frame, const RobotModel& robot, bool ahead) const;

  Options options_;
};

}  // namespace hycar::vital
