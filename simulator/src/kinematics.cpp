#include "simrob3d/kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hycar/core/input_error.h"
#include "simrob3d/ackermann_kinematics.h"
#include "simrob3d/differential_kinematics.h"

namespace simrob3d {
namespace {

[[noreturn]] void reject(const std::string& key, const std::string& problem) {
  throw hycar::InputError({.section = "robot", .key = key}, problem);
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// NaN fails every comparison, so each test is phrased to let only good values through.
void require_positive(const std::string& key, double value, const std::string& unit) {
  if (!(value > 0) || !std::isfinite(value))
    reject(key, "must be a finite number above 0 " + unit + ", got " + number(value));
}

void require_fraction(const std::string& key, double value) {
  if (!(value >= 0) || !std::isfinite(value))
    reject(key, "must be a finite fraction of at least 0, got " + number(value));
}

void validate(const KinematicsSpec& spec) {
  const bool ackermann = spec.model == KinematicsModel::Ackermann;
  require_positive("wheelbase", spec.wheelbase, "m");
  require_positive("max_speed", spec.max_speed, "m/s");
  require_positive("max_acceleration", spec.max_acceleration, "m/s^2");
  require_positive("max_turn", spec.max_turn, ackermann ? "rad" : "rad/s");
  // At a right angle the front wheel pushes straight sideways and the turning radius is 0.
  if (ackermann && spec.max_turn >= std::numbers::pi / 2)
    reject("max_turn",
           "must be a steering angle below pi/2 rad for ackermann, got " + number(spec.max_turn));
  require_fraction("command_noise", spec.command_noise);
  require_fraction("slip", spec.slip);
  require_fraction("encoder_noise", spec.encoder_noise);
}

// A controller's command reaches this point unchecked; a NaN would spread silently into the
// pose, so it stops the run here.
void require_finite(const char* what, double value) {
  if (!std::isfinite(value))
    throw std::invalid_argument(std::string("kinematics: ") + what +
                                " is not finite: " + number(value));
}

}  // namespace

std::unique_ptr<Kinematics> Kinematics::create(const KinematicsSpec& spec) {
  validate(spec);
  switch (spec.model) {
    case KinematicsModel::Ackermann:
      return std::make_unique<AckermannKinematics>(spec);
    case KinematicsModel::Differential:
      return std::make_unique<DifferentialKinematics>(spec);
  }
  throw std::logic_error("kinematics: unhandled model");
}

double Kinematics::perturbed(double value, double sigma, std::mt19937_64& rng) {
  if (sigma == 0)
    return value;
  // A fresh distribution each call: libstdc++'s caches a second variate, which would make the
  // next draw depend on more than the generator's state.
  std::normal_distribution<double> noise(0.0, sigma);
  return value * (1.0 + noise(rng));
}

double Kinematics::executed_speed(double commanded, double current, double dt,
                                  std::mt19937_64& rng) const {
  require_finite("commanded speed", commanded);
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("kinematics: cycle time must be above 0, got " + number(dt));
  const double clipped = std::clamp(commanded, -spec_.max_speed, spec_.max_speed);
  const double wanted = perturbed(clipped, spec_.command_noise, rng);
  // The motor controller ramps: the speed steps once at the start of the cycle and holds.
  const double step = spec_.max_acceleration * dt;
  return std::clamp(wanted, current - step, current + step);
}

double Kinematics::executed_turn(double commanded, std::mt19937_64& rng) const {
  require_finite("commanded turn", commanded);
  const double clipped = std::clamp(commanded, -spec_.max_turn, spec_.max_turn);
  return perturbed(clipped, spec_.command_noise, rng);
}

double Kinematics::slip_factor(std::mt19937_64& rng) const {
  // Slipping wheels can lose all the way they turned, but not drive the robot backwards.
  return std::max(0.0, perturbed(1.0, spec_.slip, rng));
}

Motion arc_motion(double distance, double dtheta) {
  if (dtheta == 0)
    return {distance, 0, 0};
  // 1 - cos would cancel catastrophically for small turns; 2 sin^2(x/2) does not.
  const double half = 0.5 * dtheta;
  const double sin_half = std::sin(half);
  return {distance * std::sin(dtheta) / dtheta, distance * 2 * sin_half * sin_half / dtheta,
          dtheta};
}

double arc_length(const Motion& motion) {
  // The chord points along the mean heading and is sin(h)/h times as long as the arc.
  const double half = 0.5 * motion.dtheta;
  const double chord = motion.dx * std::cos(half) + motion.dy * std::sin(half);
  return half == 0 ? chord : chord * half / std::sin(half);
}

}  // namespace simrob3d
