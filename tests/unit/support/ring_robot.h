#pragma once

#include <cmath>
#include <numbers>

#include "hycar/core/robot_model.h"

namespace hycar::test {

// The paper's robot as the vital layer sees it: 8 x 6 cm, Ackermann with a 6 cm wheelbase,
// 16 sonars of 30 degrees on a 3 cm ring (sensor i looks at 2 pi i / 16), reading 1 cm to 1 m.
inline RobotModel ring_robot() {
  RobotModel robot;
  robot.length = 0.08;
  robot.width = 0.06;
  robot.wheelbase = 0.06;
  robot.max_speed = 0.2;
  robot.max_turn = 0.6;
  for (int i = 0; i < 16; ++i) {
    const double a = 2 * std::numbers::pi * i / 16;
    robot.mounts.push_back(
        {i, 0, 0.03 * std::cos(a), 0.03 * std::sin(a), a, 30 * std::numbers::pi / 180, 0.01, 1.0});
  }
  return robot;
}

}  // namespace hycar::test
