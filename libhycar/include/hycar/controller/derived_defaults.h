#pragma once

#include <string>
#include <vector>

#include "hycar/core/robot_model.h"

namespace hycar::controller {

struct HycarConfig;

// What a robot's default distances, speeds and times are made of, in the symbols the formulas
// of derived_defaults() use.
struct RobotScale {
  double radius = 0;        // R: the footprint's circumradius
  double length = 0;        // L: the footprint's length
  double max_speed = 0;     // vmax
  double cruise = 0;        // v: vmax / 2
  double acceleration = 0;  // a: max_acceleration
  double cycle = 0;         // dt: the cycle time
  double range = 0;         // rho: the longest max_range of the range sensors
  double cell = 0;          // c: the grid's cell

  static RobotScale of(const RobotModel& robot, double cell);
  // "R = 0.05 m, L = 0.08 m, vmax = 0.2 m/s, v = 0.1 m/s, a = 1 m/s^2, dt = 0.1 s, rho = 1 m,
  // c = 0.01 m"
  std::string describe() const;
};

// One default that follows from the robot unless the configuration sets it: its key, its
// formula, and how it is computed and stored. A formula may use keys derived before it in
// derived_defaults()'s order (avoid_release_distance follows avoid_engage_distance, whether
// that was set or derived).
struct DerivedDefault {
  const char* section;
  const char* key;
  const char* unit;
  const char* formula;  // "2 (v^2 / 2a + v dt)"
  const char* why;      // "braking from cruise and a cycle's travel, doubled for the noise"
  double (*value)(const RobotScale&, const HycarConfig&);
  void (*set)(HycarConfig&, double);
};

// In the order they are derived.
const std::vector<DerivedDefault>& derived_defaults();
// The entry of section/key, or null when that key is not derived.
const DerivedDefault* derived_default(const std::string& section, const std::string& key);

}  // namespace hycar::controller
