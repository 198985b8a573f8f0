#pragma once

#include <mrpt/math/TPoint2D.h>

#include <vector>

#include "hycar/core/command.h"
#include "hycar/core/robot_model.h"

namespace hycar::vital {

// The echoes that lie beside the robot, and whether a command would sweep its outline into one.
//
// The stop behaviour looks ahead and behind only; a turning robot also swings its sides. An
// Ackermann robot turning right, whose reference point is the rear axle at the footprint's
// centre, moves its rear-left corner to the left; beside an obstacle on that side it brushes it
// while driving away. Each near echo is tested against the footprint at a few poses along the
// command's arc over `horizon` seconds: a command closes in when its turn brings the outline
// nearer to an echo within `margin` than it is now and than driving straight would. Only the turn
// is judged: what lies straight ahead or behind is the stop behaviour's own check, and a sonar
// cone's edge puts phantom echoes diagonally ahead of a robot driving along a wall. Costs a few
// hundred point-to-box distances per command tested.
class FootprintSweep {
 public:
  // `echoes` in the robot's frame (x forward, y left); those farther than `margin` from the
  // footprint are dropped.
  FootprintSweep(const RobotModel& robot, const std::vector<mrpt::math::TPoint2D>& echoes,
                 double margin, double horizon);

  bool empty() const { return near_.empty(); }
  bool closes_in(const Command& command) const;
  // The command with its turn reduced (towards straight) as little as keeps the outline from
  // closing in. The speed is kept; a differential robot turning on the spot may end up still.
  Command nearest_safe(const Command& command) const;

 private:
  // Distance from `p` (robot frame) to the footprint, 0 inside it.
  double outside_distance(const mrpt::math::TPoint2D& p) const;

  Drive drive_;
  double half_length_, half_width_, wheelbase_;
  double margin_, horizon_;
  std::vector<mrpt::math::TPoint2D> near_;
};

}  // namespace hycar::vital
