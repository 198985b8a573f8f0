#pragma once

#include <random>

#include "simrob3d/controller_api.h"
#include "simrob3d/kinematics.h"

namespace simrob3d {

// A car-like robot as a bicycle: the steered front wheel sits `wheelbase` ahead of the rear
// axle, whose centre is the robot's reference point. The command's turn is the steering angle.
// Odometry comes from a distance encoder on the rear axle and a steering-angle sensor.
class AckermannKinematics final : public Kinematics {
 public:
  // `spec` as validated by Kinematics::create.
  explicit AckermannKinematics(const KinematicsSpec& spec) : Kinematics(spec) {}

  Motion advance(const SR3_Command& command, double dt, std::mt19937_64& rng) override;
  Motion odometry(const Motion& truth, std::mt19937_64& rng) const override;
  double speed() const override { return speed_; }
  // wheelbase / tan(max steering)
  double min_turn_radius() const override;
  // The steering angle the wheels are at (rad, positive to the left).
  double steering() const { return steering_; }

 private:
  double speed_ = 0;
  double steering_ = 0;
};

}  // namespace simrob3d
