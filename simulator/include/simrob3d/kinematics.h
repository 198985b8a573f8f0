#pragma once

#include <memory>
#include <random>
#include <string>

#include "simrob3d/controller_api.h"

namespace simrob3d {

// A motion over one cycle, in the robot frame at the start of the cycle.
struct Motion {
  double dx = 0, dy = 0, dtheta = 0;
};

enum class KinematicsModel { Ackermann, Differential };

struct KinematicsSpec {
  KinematicsModel model = KinematicsModel::Ackermann;
  double wheelbase = 0.06;        // m: axle distance (Ackermann) or wheel separation
  double max_speed = 0.2;         // m/s
  double max_acceleration = 1.0;  // m/s^2
  double max_turn = 0.6;          // rad of steering (Ackermann) or rad/s (differential)
  double command_noise = 0.01;    // sigma as a fraction of the commanded value (paper: 1 %)
  double slip = 0.0;              // sigma of wheel slip, as a fraction of the distance driven
  double encoder_noise = 0.10;    // sigma of encoder error, fraction of each increment (10 %)
};

// Robot kinematics with actuator error and encoders. Randomness comes only from the generator
// passed in, so a run is reproducible from its seed.
class Kinematics {
 public:
  virtual ~Kinematics() = default;

  // Throws hycar::InputError for a non-physical spec.
  static std::unique_ptr<Kinematics> create(const KinematicsSpec& spec);

  // The motion the robot really makes when `command` is applied for `dt`, with command noise,
  // slip and the speed/acceleration/turn limits.
  virtual Motion advance(const SR3_Command& command, double dt, std::mt19937_64& rng) = 0;
  // What the encoders report for a true motion.
  virtual Motion odometry(const Motion& truth, std::mt19937_64& rng) const = 0;
  // Current speed after limits (m/s), for the record.
  virtual double speed() const = 0;
  // The smallest radius the robot can drive a curve with (m): 0 for one that turns on the spot.
  // Planned paths are measured against it.
  virtual double min_turn_radius() const = 0;

  const KinematicsSpec& spec() const { return spec_; }

 protected:
  explicit Kinematics(const KinematicsSpec& spec) : spec_(spec) {}

  // The actuator stage both models share, in this order each cycle: the command is clipped to
  // the limits, then perturbed by command noise; the speed then moves from `current` towards it
  // by at most max_acceleration * dt.
  double executed_speed(double commanded, double current, double dt, std::mt19937_64& rng) const;
  double executed_turn(double commanded, std::mt19937_64& rng) const;
  // The factor slip applies to the arc driven this cycle.
  double slip_factor(std::mt19937_64& rng) const;
  // value * (1 + N(0, sigma)); draws nothing when sigma is 0.
  static double perturbed(double value, double sigma, std::mt19937_64& rng);

  KinematicsSpec spec_;
};

// The exact motion along a circular arc of signed length `distance` over which the heading turns
// by `dtheta`: a straight line when dtheta is 0, a turn on the spot when distance is 0.
Motion arc_motion(double distance, double dtheta);
// The signed length of the arc a motion was made along (the inverse of arc_motion for
// |dtheta| < 2 pi).
double arc_length(const Motion& motion);

}  // namespace simrob3d
