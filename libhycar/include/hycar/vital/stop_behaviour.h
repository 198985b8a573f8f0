#pragma once

#include "hycar/vital/behaviour.h"

namespace hycar::vital {

// Stop (paper §2.1.3, behaviour i): halts the robot before it drives into a reading closer than
// `safety_distance` to its outline, ahead or behind, and whatever it does when it has bumped into
// something. Its veto forbids the blocked direction only, so a robot at a wall can still reverse.
// With echoes beside the robot it also engages, forbidding nothing outright but narrowing the turn
// of a command that would swing the footprint's sides or corners into them.
class StopBehaviour final : public Behaviour {
 public:
  struct Options {
    double safety_distance = 0.03;  // m, from the footprint's edge
    // Half-width of the sector ahead (or behind, when reversing) whose readings count, rad.
    double sector_half_angle = 0.6;
    // Seconds of a command's arc along which the footprint is swept against the echoes within
    // `sweep_margin` of it (FootprintSweep); 0: the sides are not watched.
    double sweep_horizon = 0.2;
    double sweep_margin = 0.02;  // m
  };

  explicit StopBehaviour(const Options& options) : options_(options) {}
  BehaviourKind kind() const override { return BehaviourKind::Stop; }
  Proposal propose(const SensorFrame& frame, const VitalContext& context) override;

 private:
  // Where the readings' echoes may lie, in the robot's frame: each cone's axis and edges.
  static std::vector<mrpt::math::TPoint2D> echoes(const SensorFrame& frame,
                                                  const RobotModel& robot);
  // Distance from the footprint's front (or back) edge to the nearest echo in the sector there.
  double nearest_gap(const std::vector<mrpt::math::TPoint2D>& echoes, const RobotModel& robot,
                     bool ahead) const;

  Options options_;
};

}  // namespace hycar::vital
