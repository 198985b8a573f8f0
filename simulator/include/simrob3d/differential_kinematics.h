#pragma once

#include <random>

#include "simrob3d/controller_api.h"
#include "simrob3d/kinematics.h"

namespace simrob3d {

// Two driven wheels `wheelbase` apart on one axle, whose centre is the robot's reference point.
// The command's turn is the angular rate. Odometry comes from an encoder on each wheel.
class DifferentialKinematics final : public Kinematics {
 public:
  // `spec` as validated by Kinematics::create.
  explicit DifferentialKinematics(const KinematicsSpec& spec) : Kinematics(spec) {}

  Motion advance(const SR3_Command& command, double dt, std::mt19937_64& rng) override;
  Motion odometry(const Motion& truth, std::mt19937_64& rng) const override;
  double speed() const override { return speed_; }
  double min_turn_radius() const override { return 0; }

 private:
  double speed_ = 0;
};

}  // namespace simrob3d
