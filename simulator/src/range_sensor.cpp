#include "simrob3d/range_sensor.h"

#include <algorithm>
#include <cmath>

#include "hycar/core/input_error.h"
#include "simrob3d/world.h"

namespace simrob3d {
namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void bad(const std::string& section, const std::string& key, const std::string& what) {
  throw hycar::InputError({.section = section, .key = key}, what);
}

}  // namespace

void RangeSensorSpec::validate(const std::string& section) const {
  if (!(min_range >= 0))
    bad(section, "min_range", "must be >= 0");
  if (!(max_range > min_range)) {
    bad(section, "max_range",
        "must be larger than min_range (" + std::to_string(min_range) + " m)");
  }
  if (!(noise >= 0))
    bad(section, "noise", "must be >= 0");
  if (kind == SR3_SONAR && !(aperture > 0 && aperture < kPi)) {
    bad(section, "aperture_deg", "a sonar cone must be wider than 0 and narrower than 180 degrees");
  }
  if (kind == SR3_LASER && !(aperture > 0 && aperture <= 2 * kPi)) {
    bad(section, "aperture_deg", "a laser scan must span more than 0 and at most 360 degrees");
  }
  if (!(vertical_aperture >= 0 && vertical_aperture < kPi))
    bad(section, "vertical_aperture_deg", "must be at least 0 and narrower than 180 degrees");
  if (kind == SR3_LASER && beams < 1)
    bad(section, "beams", "must be at least 1");
}

SR3_SensorInfo RangeSensorSpec::info() const {
  SR3_SensorInfo i{};
  i.id = id;
  i.kind = kind;
  i.x = x;
  i.y = y;
  i.theta = theta;
  i.aperture = kind == SR3_INFRARED ? 0.0 : aperture;
  i.min_range = min_range;
  i.max_range = max_range;
  i.beams = kind == SR3_LASER ? beams : 1;
  return i;
}

void read_sensor(const World& world, const mrpt::math::TPose2D& robot,
                 const RangeSensorSpec& sensor, std::mt19937_64& rng, std::vector<SR3_Reading>& out,
                 std::size_t self) {
  const double c = std::cos(robot.phi), s = std::sin(robot.phi);
  const mrpt::math::TPoint2D origin{robot.x + c * sensor.x - s * sensor.y,
                                    robot.y + s * sensor.x + c * sensor.y};
  const double heading = robot.phi + sensor.theta;
  const int beams = sensor.kind == SR3_LASER ? sensor.beams : 1;
  for (int b = 0; b < beams; ++b) {
    double axis = heading;
    double cone = sensor.kind == SR3_SONAR ? sensor.aperture : 0.0;
    if (sensor.kind == SR3_LASER && beams > 1) {
      axis = heading - sensor.aperture / 2 + sensor.aperture * b / (beams - 1);
    }
    const double truth = world.nearest_in_3d_cone(origin, sensor.z, axis, cone,
                                                  sensor.vertical_aperture, sensor.max_range, self);
    double range = sensor.max_range;
    if (truth < sensor.max_range) {
      std::normal_distribution<double> noise(0.0, sensor.noise * truth);
      range = std::clamp(truth + (sensor.noise > 0 ? noise(rng) : 0.0), sensor.min_range,
                         sensor.max_range);
    }
    out.push_back({sensor.id, b, range});
  }
}

std::vector<RangeSensorSpec> sonar_ring(int count, const std::vector<double>& angles,
                                        double mount_radius, double aperture, double min_range,
                                        double max_range, double noise) {
  std::vector<RangeSensorSpec> ring;
  const int n = angles.empty() ? count : static_cast<int>(angles.size());
  for (int i = 0; i < n; ++i) {
    const double angle = angles.empty() ? 2 * kPi * i / n : angles[static_cast<std::size_t>(i)];
    RangeSensorSpec s;
    s.id = i;
    s.kind = SR3_SONAR;
    s.x = mount_radius * std::cos(angle);
    s.y = mount_radius * std::sin(angle);
    s.theta = angle;
    s.aperture = aperture;
    s.min_range = min_range;
    s.max_range = max_range;
    s.noise = noise;
    ring.push_back(s);
  }
  return ring;
}

ReadingRay reading_ray(const RangeSensorSpec& s, const SR3_Reading& r,
                       const mrpt::math::TPose2D& robot) {
  const double c = std::cos(robot.phi), sn = std::sin(robot.phi);
  ReadingRay ray{{robot.x + c * s.x - sn * s.y, robot.y + sn * s.x + c * s.y}, robot.phi + s.theta};
  if (s.kind == SR3_LASER && s.beams > 1)
    ray.axis += -s.aperture / 2 + s.aperture * r.beam / (s.beams - 1);
  return ray;
}

}  // namespace simrob3d
