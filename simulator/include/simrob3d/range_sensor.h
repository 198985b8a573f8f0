#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "simrob3d/controller_api.h"

namespace simrob3d {

class World;

// A range sensor on the robot: sonar (a cone), infrared (a narrow beam) or a laser scanner
// (`beams` beams over `aperture`). Noise is Gaussian with sigma = noise x true range.
struct RangeSensorSpec {
  int id = 0;
  SR3_SensorKind kind = SR3_SONAR;
  double x = 0, y = 0, theta = 0;        // mounting pose on the robot
  double z = 0.10;                       // mount height above the floor, m
  double aperture = 0.5235987755982988;  // rad; sonar cone width, laser scan width
  double vertical_aperture = 0;          // rad, full height of the cone (0: in its plane)
  double min_range = 0.01, max_range = 1.0;
  double noise = 0.05;
  int beams = 1;
  int period_cycles = 1;  // read every this many cycles: the sensor's rate

  bool reads_at(std::uint64_t cycle) const {
    return cycle % static_cast<std::uint64_t>(period_cycles) == 0;
  }

  // Throws hycar::InputError naming `section` and the key for ranges, apertures, noise.
  void validate(const std::string& section) const;
  SR3_SensorInfo info() const;
};

// Appends this cycle's readings of `sensor` for a robot at `robot`: the nearest echo in the cone
// (sonar), along the beam (infrared, each laser beam), max_range when nothing answers.
// `self` is the robot's index in the world, whose own body its sensors do not see.
void read_sensor(const World& world, const mrpt::math::TPose2D& robot,
                 const RangeSensorSpec& sensor, std::mt19937_64& rng, std::vector<SR3_Reading>& out,
                 std::size_t self = 0);

// Where a reading was taken from and which way it looked, for a robot at `robot`: the mount's
// point and axis, a laser beam's own axis.
struct ReadingRay {
  mrpt::math::TPoint2D origin;
  double axis = 0;
};
ReadingRay reading_ray(const RangeSensorSpec& sensor, const SR3_Reading& reading,
                       const mrpt::math::TPose2D& robot);

// The paper's rig: sonars around the robot at `angles` (rad; empty: `count` evenly spaced),
// `mount_radius` from its centre, facing outwards.
std::vector<RangeSensorSpec> sonar_ring(int count, const std::vector<double>& angles,
                                        double mount_radius, double aperture, double min_range,
                                        double max_range, double noise);

}  // namespace simrob3d
