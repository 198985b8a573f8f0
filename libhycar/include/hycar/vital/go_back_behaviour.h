#pragma once

#include <deque>

#include "hycar/vital/behaviour.h"

namespace hycar::vital {

// Go back (paper §2.1.3, behaviour v): reverses out when the robot makes no progress although
// it is told, or wants, to drive forward (wheels against an obstacle the sensors missed, or held
// by the stop behaviour at an obstacle in the way), or when it is
// boxed in: something close ahead and on both sides. It then backs up for `back_cycles` cycles,
// an Ackermann robot with the steering turned against the way it was turning so that the nose
// swings clear. The stop behaviour still guards what is behind.
class GoBackBehaviour final : public Behaviour {
 public:
  struct Options {
    int stall_cycles = 10;          // cycles of forward command looked at
    double stall_distance = 0.005;  // m: less progress than this over them is a stall
    double boxed_distance = 0.04;   // m from the footprint, ahead and on both sides
    double back_speed = 0.05;       // m/s
    int back_cycles = 15;
  };

  explicit GoBackBehaviour(const Options& options) : options_(options) {}
  BehaviourKind kind() const override { return BehaviourKind::GoBack; }
  Proposal propose(const SensorFrame& frame, const VitalContext& context) override;

 private:
  bool boxed_in(const SensorFrame& frame, const RobotModel& robot) const;

  Options options_;
  std::deque<double> progress_;  // distance of each recent cycle driven under a forward command
  int backing_ = 0;              // cycles of reversing left
  double back_turn_ = 0;
};

}  // namespace hycar::vital
