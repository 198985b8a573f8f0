// The sensor sections of a scenario ([sonar], [infrared], [laser]) and the sensors they make.
#include <cstdlib>
#include <sstream>

#include "simrob3d/scenario.h"

namespace simrob3d {
namespace {

using hycar::config::Range;
using hycar::config::SectionSchema;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// How a ring of sensors is read and placed, the same for sonars and infrared rangers: their
// rate, angles and poses.
template <class O>
std::vector<typename SectionSchema<O>::Key> ring_placement() {
  return {{"period_cycles", &O::period_cycles, "cycles", Range::between(1, 1e6),
           "read every this many cycles (the sensor's rate)"},
          {"angles_deg",
           &O::angles_deg,
           "deg",
           {},
           "mounting angles around the robot (0 = forward, counter-clockwise); empty: count, "
           "evenly"},
          {"poses",
           &O::poses,
           "m, m, deg",
           {},
           "one 'x y theta_deg' or 'x y theta_deg height' mounting pose per sensor; when given, "
           "count and angles_deg are ignored"}};
}

// A ring's own `keys`, then its placement's.
template <class O>
std::vector<typename SectionSchema<O>::Key> with_ring_placement(
    std::vector<typename SectionSchema<O>::Key> keys) {
  for (auto& k : ring_placement<O>())
    keys.push_back(std::move(k));
  return keys;
}

}  // namespace

const SectionSchema<SonarOptions>& SonarOptions::schema() {
  static const SectionSchema<SonarOptions> s{
      "sonar", "A ring of sonars evenly around the robot, facing outwards",
      with_ring_placement<SonarOptions>(
          {{"count", &SonarOptions::count, "", Range::between(0, 256), "number of sonars"},
           {"mount_radius", &SonarOptions::mount_radius, "m", Range::at_least(0),
            "distance of each sonar from the robot's centre"},
           {"aperture_deg", &SonarOptions::aperture_deg, "deg", Range::open(0, 180), "cone width"},
           {"vertical_aperture_deg", &SonarOptions::vertical_aperture_deg, "deg",
            Range::between(0, 179),
            "cone height, up and down from the mount (a 3-D model world); 0: aperture_deg, a round "
            "cone"},
           {"mount_height", &SonarOptions::mount_height, "m", Range::at_least(0),
            "height above the floor (a 3-D model world); 0: [world] sensor_height"},
           {"min_range", &SonarOptions::min_range, "m", Range::at_least(0),
            "closest echo reported"},
           {"max_range", &SonarOptions::max_range, "m", Range::above(0),
            "range when nothing answers"},
           {"noise", &SonarOptions::noise, "fraction", Range::at_least(0),
            "sigma relative to the range (paper: 0.05)"}})};
  return s;
}

const SectionSchema<InfraredOptions>& InfraredOptions::schema() {
  static const SectionSchema<InfraredOptions> s{
      "infrared", "Narrow-beam infrared rangers evenly around the robot",
      with_ring_placement<InfraredOptions>(
          {{"count", &InfraredOptions::count, "", Range::between(0, 256), "number of sensors"},
           {"mount_radius", &InfraredOptions::mount_radius, "m", Range::at_least(0),
            "distance from the robot's centre"},
           {"vertical_aperture_deg", &InfraredOptions::vertical_aperture_deg, "deg",
            Range::between(0, 179),
            "spread of the beam up and down from the mount (a 3-D model world); 0: a beam"},
           {"mount_height", &InfraredOptions::mount_height, "m", Range::at_least(0),
            "height above the floor (a 3-D model world); 0: [world] sensor_height"},
           {"min_range", &InfraredOptions::min_range, "m", Range::at_least(0), "closest reading"},
           {"max_range", &InfraredOptions::max_range, "m", Range::above(0), "longest reading"},
           {"noise", &InfraredOptions::noise, "fraction", Range::at_least(0),
            "sigma relative to the range"}})};
  return s;
}

const SectionSchema<LaserOptions>& LaserOptions::schema() {
  static const SectionSchema<LaserOptions> s{
      "laser",
      "A forward-facing laser scanner (beams = 0: none)",
      {{"beams", &LaserOptions::beams, "", Range::between(0, 100000), "beams per scan"},
       {"aperture_deg", &LaserOptions::aperture_deg, "deg", Range::between(0, 360), "scan width"},
       {"min_range", &LaserOptions::min_range, "m", Range::at_least(0), "closest reading"},
       {"max_range", &LaserOptions::max_range, "m", Range::above(0), "longest reading"},
       {"noise", &LaserOptions::noise, "fraction", Range::at_least(0),
        "sigma relative to the range"},
       {"period_cycles", &LaserOptions::period_cycles, "cycles", Range::between(1, 1e6),
        "read every this many cycles (the sensor's rate)"},
       {"x", &LaserOptions::x, "m", {}, "mounting position along the robot's x"},
       {"y", &LaserOptions::y, "m", {}, "mounting position along the robot's y"},
       {"theta_deg", &LaserOptions::theta_deg, "deg", {}, "mounting direction"},
       {"mount_height", &LaserOptions::mount_height, "m", Range::at_least(0),
        "height of the scan plane above the floor (a 3-D model world); 0: [world] "
        "sensor_height"}}};
  return s;
}

namespace {

std::vector<double> radians(const std::vector<std::string>& degrees) {
  std::vector<double> out;
  for (const auto& d : degrees)
    out.push_back(std::strtod(d.c_str(), nullptr) * kDeg);
  return out;
}

}  // namespace

namespace {

// What a [sonar] or [infrared] section says of all its sensors.
struct SensorGroup {
  SR3_SensorKind kind;
  int count;
  const std::vector<std::string>& angles_deg;
  const std::vector<std::string>& poses;
  double mount_radius, aperture, vertical_aperture, mount_height;
  double min_range, max_range, noise;
  int period_cycles;
};

// The group's sensors, numbered on from `all`: a ring, or one per "x y theta_deg [height]" pose.
void add_group(const SensorGroup& g, std::vector<RangeSensorSpec>& all) {
  auto ring = sonar_ring(g.count, radians(g.angles_deg), g.mount_radius, g.aperture, g.min_range,
                         g.max_range, g.noise);
  if (!g.poses.empty())
    ring = sonar_ring(static_cast<int>(g.poses.size()), {}, 0.0, g.aperture, g.min_range,
                      g.max_range, g.noise);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    RangeSensorSpec& sensor = ring[i];
    sensor.z = g.mount_height;
    if (!g.poses.empty()) {
      std::istringstream in(g.poses[i]);
      double theta_deg = 0;
      in >> sensor.x >> sensor.y >> theta_deg;
      sensor.theta = theta_deg * kDeg;
      if (double height = 0; in >> height)
        sensor.z = height;
    }
    sensor.id = static_cast<int>(all.size());
    sensor.kind = g.kind;
    sensor.vertical_aperture = g.vertical_aperture;
    sensor.period_cycles = g.period_cycles;
    all.push_back(sensor);
  }
}

// A mount height of 0 is the world's sensor height.
double mount_height(double given, const WorldOptions& world) {
  return given > 0 ? given : world.sensor_height;
}

}  // namespace

std::vector<RangeSensorSpec> Scenario::sensors() const {
  std::vector<RangeSensorSpec> all;
  add_group({.kind = SR3_SONAR,
             .count = sonar.count,
             .angles_deg = sonar.angles_deg,
             .poses = sonar.poses,
             .mount_radius = sonar.mount_radius,
             .aperture = sonar.aperture_deg * kDeg,
             .vertical_aperture = (sonar.vertical_aperture_deg > 0 ? sonar.vertical_aperture_deg
                                                                   : sonar.aperture_deg) *
                                  kDeg,
             .mount_height = mount_height(sonar.mount_height, world),
             .min_range = sonar.min_range,
             .max_range = sonar.max_range,
             .noise = sonar.noise,
             .period_cycles = sonar.period_cycles},
            all);
  add_group({.kind = SR3_INFRARED,
             .count = infrared.count,
             .angles_deg = infrared.angles_deg,
             .poses = infrared.poses,
             .mount_radius = infrared.mount_radius,
             .aperture = 0.0,
             .vertical_aperture = infrared.vertical_aperture_deg * kDeg,
             .mount_height = mount_height(infrared.mount_height, world),
             .min_range = infrared.min_range,
             .max_range = infrared.max_range,
             .noise = infrared.noise,
             .period_cycles = infrared.period_cycles},
            all);
  if (laser.beams > 0) {
    RangeSensorSpec l;
    l.id = static_cast<int>(all.size());
    l.kind = SR3_LASER;
    l.x = laser.x;
    l.y = laser.y;
    l.z = mount_height(laser.mount_height, world);
    l.theta = laser.theta_deg * kDeg;
    l.aperture = laser.aperture_deg * kDeg;
    l.vertical_aperture = 0;
    l.beams = laser.beams;
    l.min_range = laser.min_range;
    l.max_range = laser.max_range;
    l.noise = laser.noise;
    l.period_cycles = laser.period_cycles;
    all.push_back(l);
  }
  return all;
}

}  // namespace simrob3d
