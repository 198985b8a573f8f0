#pragma once

namespace hycar {

// What the controller sends the actuators in one cycle (the paper's Send_Command): speed along
// the robot's x axis (m/s) and turn (differential drive: rate, rad/s; Ackermann: steering angle,
// rad, positive to the left).
struct Command {
  double speed = 0;
  double turn = 0;
};

}  // namespace hycar
