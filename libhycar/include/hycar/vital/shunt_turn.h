#pragma once

#include "hycar/core/command.h"
#include "hycar/core/robot_model.h"
#include "hycar/core/sensor_frame.h"

namespace hycar::vital {

// An Ackermann robot turning round where it stands: legs in reverse at full lock one way and
// forward at full lock the other, each of which turns the heading the same way, as a driver
// turns a car in a narrow street. Per metre driven it turns no faster than circling at full
// lock, but it stays within about one leg of where it began, where the circle sweeps twice the
// turning radius (18 cm for the paper's car) sideways, into whatever passes beside it: a cart
// drove into the car circling back to a waypoint behind it beside the cart's lane.
//
// The first leg reverses, which also takes the robot towards a target behind it. A leg ends after
// `leg_length` of odometry, or when the robot has stood still for two cycles (a safety veto holds
// it: the other direction is tried). The side to turn to is fixed at the start, so that a target
// straight behind cannot make it change its mind every cycle.
class ShuntTurn {
 public:
  // 0: no shunting, the caller circles at full lock instead.
  explicit ShuntTurn(double leg_length) : leg_length_(leg_length) {}

  // Whether a robot whose way lies at `bearing` (rad, from the heading) should shunt: from
  // 90 degrees off on, and once shunting until it is within 60 degrees, so that pure pursuit takes
  // over a target it can reach and the two do not take turns at one angle.
  bool needed(double bearing) const;

  // This cycle's command, turning the heading towards the side of `bearing` (rad, from the
  // heading) at `speed` (m/s, > 0). `odometry` is the motion since the previous frame.
  Command command(double bearing, double speed, const RobotModel& robot, const Odometry& odometry);
  // The manoeuvre is over (the target came round, or another behaviour has taken over).
  void reset() { active_ = false; }

 private:
  double leg_length_;
  bool active_ = false;
  bool reversing_ = true;
  double side_ = 1;
  double travelled_ = 0;
  int still_cycles_ = 0;
};

}  // namespace hycar::vital
