#include "simrob3d/scenario.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "hycar/core/data_path.h"
#include "hycar/core/input_error.h"
#include "hycar/core/version.h"

namespace simrob3d {
namespace {

using hycar::config::Range;
using hycar::config::SectionSchema;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<mrpt::math::TPoint2D> parse_points(const hycar::config::ConfigFile& file,
                                               const std::string& section,
                                               const std::vector<std::string>& items) {
  std::vector<mrpt::math::TPoint2D> points;
  for (const auto& item : items) {
    std::istringstream in(item);
    double x = 0, y = 0;
    std::string rest;
    if (!(in >> x >> y) || (in >> rest)) {
      file.fail(section, "waypoints", "'" + item + "' is not an 'x y' pair (metres)");
    }
    points.push_back({x, y});
  }
  return points;
}

}  // namespace

const SectionSchema<RunOptions>& RunOptions::schema() {
  static const SectionSchema<RunOptions> s{
      "run",
      "Length and clock of a run",
      {{"cycles", &RunOptions::cycles, "", Range::between(1, 1e8), "simulation cycles per run"},
       {"cycle_time", &RunOptions::cycle_time, "s", Range::open(0, 10), "simulated time per cycle"},
       {"seed", &RunOptions::seed, "", Range::at_least(0),
        "base seed; --seed overrides it and batch runs derive theirs from it"},
       {"stop_when_finished",
        &RunOptions::stop_when_finished,
        "",
        {},
        "end the run when the controller reports its task over (a mission done); false: always "
        "run every cycle"},
       {"pace",
        hycar::config::enum_member<&RunOptions::pace>(),
        "",
        {},
        "none: cycles as fast as they compute; realtime: the frame of simulated time t is not "
        "handed to the controller before t seconds of wall time have passed since the first, for "
        "a controller that runs on its own clock",
        {"none", "realtime"}},
       {"rawlog",
        &RunOptions::rawlog,
        "",
        {},
        "also write run.rawlog, the run as an MRPT rawlog (odometry actions, sonar, infrared and "
        "laser observations), and run_groundtruth.txt beside it; hycar run --rawlog asks for it "
        "too"},
       {"video",
        hycar::config::enum_member<&RunOptions::video>(),
        "",
        {},
        "also write run.mp4: true: top-down frames of the map, the world, the robot, its sonar "
        "cones and what the observers draw (plans, overlay cells, estimate, sequencer state); "
        "3d: the 3-D scene of the same, rendered offscreen from a chase camera beside a fixed "
        "one; false: none. hycar run --video sets true, --video-3d 3d",
        {"false", "true", "3d"}},
       {"video_period_cycles", &RunOptions::video_period_cycles, "", Range::between(1, 1e6),
        "cycles per video frame"},
       {"video_fps", &RunOptions::video_fps, "", Range::between(1, 120),
        "video frames per second of playback"},
       {"record_drawing",
        &RunOptions::record_drawing,
        "",
        {},
        "also write drawing.txt: what the observers draw (estimate, particles, plans, overlay "
        "cells, captions) every video_period_cycles cycles, which hycar view then draws over "
        "the finished run"}}};
  return s;
}

const SectionSchema<WorldOptions>& WorldOptions::schema() {
  static const SectionSchema<WorldOptions> s{
      "world",
      "The map the robot is given and the world it drives in",
      {{"map", &WorldOptions::map, "", {}, "DXF blueprint given to the controller side"},
       {"model",
        &WorldOptions::model,
        "",
        {},
        "3-D model of the world (.3ds, .obj, ...); empty: extrude world_dxf or the map"},
       {"world_dxf",
        &WorldOptions::world_dxf,
        "",
        {},
        "a modified blueprint the world is built from; empty: the map itself"},
       {"model_metres_per_unit", &WorldOptions::model_metres_per_unit, "m", Range::above(0),
        "size of one model unit"},
       {"model_up_axis",
        hycar::config::enum_member<&WorldOptions::model_up_axis>(),
        "",
        {},
        "the model's up axis",
        {"y", "z"}},
       {"sensor_height", &WorldOptions::sensor_height, "m", Range::above(0),
        "height of the plane the model is cut at"},
       {"wall_height", &WorldOptions::wall_height, "m", Range::above(0),
        "height the walls of a blueprint world (no model) stand to in the 3-D scene"},
       {"model_max_memory_mib", &WorldOptions::model_max_memory_mib, "MiB", Range::above(0),
        "memory the model's import may take; a model needing more is refused (the import runs "
        "in a child process with this address-space limit)"}}};
  return s;
}

const SectionSchema<RobotOptions>& RobotOptions::schema() {
  static const SectionSchema<RobotOptions> s{
      "robot",
      "The robot: kinematics, footprint, actuator and encoder error, start pose",
      {{"kinematics",
        hycar::config::enum_member<&RobotOptions::kinematics>(),
        "",
        {},
        "drive model",
        {"ackermann", "differential"}},
       {"length", &RobotOptions::length, "m", Range::above(0), "footprint along x"},
       {"width", &RobotOptions::width, "m", Range::above(0), "footprint along y"},
       {"height", &RobotOptions::height, "m", Range::at_least(0),
        "top of the body above the floor, up to which it meets a 3-D model world; 0: the "
        "height of its highest sensor"},
       {"ground_clearance", &RobotOptions::ground_clearance, "m", Range::at_least(0),
        "what it drives over in a 3-D model world (thresholds, a floor's own thickness); 0: a "
        "fifth of its height"},
       {"wheelbase", &RobotOptions::wheelbase, "m", Range::above(0),
        "axle distance (Ackermann) or wheel separation (differential)"},
       {"max_speed", &RobotOptions::max_speed, "m/s", Range::above(0), "speed limit"},
       {"max_acceleration", &RobotOptions::max_acceleration, "m/s^2", Range::above(0),
        "acceleration limit"},
       {"max_turn_deg", &RobotOptions::max_turn_deg, "deg or deg/s", Range::above(0),
        "steering limit (Ackermann) or turn-rate limit (differential)"},
       {"command_noise", &RobotOptions::command_noise, "fraction", Range::at_least(0),
        "sigma of the executed command, relative (paper: 0.01)"},
       {"slip", &RobotOptions::slip, "fraction", Range::at_least(0),
        "sigma of wheel slip, relative to the distance driven"},
       {"encoder_noise", &RobotOptions::encoder_noise, "fraction", Range::at_least(0),
        "sigma of encoder error, relative (paper: 0.10)"},
       {"start_x", &RobotOptions::start_x, "m", {}, "start pose x"},
       {"start_y", &RobotOptions::start_y, "m", {}, "start pose y"},
       {"start_theta_deg", &RobotOptions::start_theta_deg, "deg", {}, "start heading"}}};
  return s;
}

KinematicsSpec RobotOptions::kinematics_spec() const {
  KinematicsSpec k;
  k.model = kinematics;
  k.wheelbase = wheelbase;
  k.max_speed = max_speed;
  k.max_acceleration = max_acceleration;
  k.max_turn = max_turn_deg * kDeg;
  k.command_noise = command_noise;
  k.slip = slip;
  k.encoder_noise = encoder_noise;
  return k;
}

double RobotOptions::body_top(const std::vector<RangeSensorSpec>& sensors, double bare) const {
  if (height > 0)
    return height;
  double top = 0;
  for (const auto& s : sensors)
    top = std::max(top, s.z);
  return top > 0 ? top : bare;
}

double RobotOptions::body_bottom(const std::vector<RangeSensorSpec>& sensors, double bare) const {
  return ground_clearance > 0 ? ground_clearance : body_top(sensors, bare) / 5;
}

const SectionSchema<ControllerOptions>& ControllerOptions::schema() {
  static const SectionSchema<ControllerOptions> s{
      "controller",
      "What drives the robot",
      {{"type",
        hycar::config::enum_member<&ControllerOptions::type>(),
        "",
        {},
        "trajectory: the built-in driver (plays the operator, steers by ground truth); plugin: "
        "a shared library behind controller_api.h; hycar: the HyCAR controller built into the "
        "hycar program (the same code as libhycar_controller.so)",
        {"trajectory", "plugin", "hycar"}},
       {"library", &ControllerOptions::library, "", {}, "plugin: path of the shared library"},
       {"parameters",
        &ControllerOptions::parameters,
        "",
        {},
        "plugin: text handed to the controller"},
       {"waypoints",
        &ControllerOptions::waypoints,
        "m",
        {},
        "trajectory: 'x y' pairs visited in order, then again from the first"},
       {"speed", &ControllerOptions::speed, "m/s", Range::above(0), "trajectory: cruise speed"}}};
  return s;
}

const SectionSchema<ObstacleOptions>& ObstacleOptions::schema() {
  static const SectionSchema<ObstacleOptions> s{
      "obstacle",
      "One obstacle in the world (not in the robot's map): [obstacle.NAME]",
      {{"shape",
        hycar::config::enum_member<&ObstacleOptions::shape>(),
        "",
        {},
        "outline",
        {"box", "circle"}},
       {"x", &ObstacleOptions::x, "m", {}, "start position x"},
       {"y", &ObstacleOptions::y, "m", {}, "start position y"},
       {"theta_deg", &ObstacleOptions::theta_deg, "deg", {}, "box orientation"},
       {"length", &ObstacleOptions::length, "m", Range::above(0), "box size along its x"},
       {"width", &ObstacleOptions::width, "m", Range::above(0), "box size along its y"},
       {"radius", &ObstacleOptions::radius, "m", Range::above(0), "circle radius"},
       {"waypoints", &ObstacleOptions::waypoints, "m", {}, "'x y' pairs it moves along"},
       {"speed", &ObstacleOptions::speed, "m/s", Range::at_least(0), "speed along the waypoints"},
       {"cyclic", &ObstacleOptions::cyclic, "", {}, "back to the first waypoint after the last"},
       {"present", &ObstacleOptions::present, "", {}, "there from the start"}}};
  return s;
}

const SectionSchema<ObstacleEvent>& event_schema() {
  static const SectionSchema<ObstacleEvent> s{
      "event",
      "A scheduled change to an obstacle: [event.NAME]",
      {{"time", &ObstacleEvent::time, "s", Range::at_least(0), "when it happens"},
       {"obstacle", &ObstacleEvent::obstacle, "", {}, "NAME of the [obstacle.NAME] it acts on"},
       {"action",
        hycar::config::enum_member<&ObstacleEvent::action>(),
        "",
        {},
        "what happens",
        {"appear", "disappear", "move_to"}},
       {"x", &ObstacleEvent::x, "m", {}, "move_to: new x"},
       {"y", &ObstacleEvent::y, "m", {}, "move_to: new y"}}};
  return s;
}

namespace {

// A relative path belongs to the file that wrote it: a cell or robot file brought in by
// @include names its map from where it lies, not from where the including file does. Found
// there, the path is made whole, so that the run's config.ini, written into another directory,
// still names the same file (hycar run on it repeats the run, hycar view replays it). Not
// found there, it is left for resolve() (beside the scenario, the working directory, the data
// directory), as before.
void anchor(const hycar::config::ConfigFile& file, const char* section, const char* key,
            std::string& value) {
  if (value.empty() || std::filesystem::path(value).is_absolute() || !file.value(section, key))
    return;
  const std::string declared = file.where(section, key).file;
  if (declared.empty())
    return;
  std::error_code ec;
  const auto beside =
      std::filesystem::absolute(std::filesystem::path(declared).parent_path() / value, ec);
  if (!ec && std::filesystem::exists(beside, ec))
    value = beside.lexically_normal().string();
}

}  // namespace

void Scenario::register_sections(hycar::config::SchemaRegistry& registry) {
  hycar::maps::MapsConfig::register_sections(registry);
  registry.add(RunOptions::schema())
      .add(WorldOptions::schema())
      .add(RobotOptions::schema())
      .add(SonarOptions::schema())
      .add(InfraredOptions::schema())
      .add(LaserOptions::schema())
      .add(ControllerOptions::schema())
      .add_family(ObstacleOptions::schema())
      .add_family(event_schema())
      .add_family(FaultOptions::schema());
}

Scenario Scenario::load(const std::filesystem::path& path) {
  const auto file = hycar::config::ConfigFile::load(path);
  hycar::config::SchemaRegistry registry;
  register_sections(registry);
  registry.check_sections(file);
  return from_file(file, path);
}

Scenario Scenario::from_file(const hycar::config::ConfigFile& file,
                             const std::filesystem::path& path) {
  Scenario sc;
  sc.file = path.string();
  sc.name = path.stem().string();
  sc.maps = hycar::maps::MapsConfig::load(file);
  sc.run = RunOptions::schema().load(file);
  sc.world = WorldOptions::schema().load(file);
  sc.robot = RobotOptions::schema().load(file);
  sc.sonar = SonarOptions::schema().load(file);
  sc.infrared = InfraredOptions::schema().load(file);
  sc.laser = LaserOptions::schema().load(file);
  sc.controller = ControllerOptions::schema().load(file);
  anchor(file, "world", "map", sc.world.map);
  anchor(file, "world", "model", sc.world.model);
  anchor(file, "world", "world_dxf", sc.world.world_dxf);
  anchor(file, "controller", "library", sc.controller.library);
  for (const auto& section : file.sections()) {
    if (section.rfind("obstacle.", 0) == 0) {
      const ObstacleOptions o = ObstacleOptions::schema().load(file, section);
      ObstacleSpec spec;
      spec.name = section.substr(9);
      spec.shape = o.shape;
      spec.x = o.x;
      spec.y = o.y;
      spec.theta = o.theta_deg * kDeg;
      spec.length = o.length;
      spec.width = o.width;
      spec.radius = o.radius;
      spec.waypoints = parse_points(file, section, o.waypoints);
      spec.speed = o.speed;
      spec.cyclic = o.cyclic;
      spec.present = o.present;
      sc.obstacles.push_back(spec);
    }
  }
  for (const auto& section : file.sections()) {
    if (section.rfind("event.", 0) != 0)
      continue;
    ObstacleEvent e = event_schema().load(file, section);
    bool known = false;
    for (const auto& o : sc.obstacles)
      known = known || o.name == e.obstacle;
    if (!known)
      file.fail(section, "obstacle", "no [obstacle." + e.obstacle + "] section");
    sc.events.push_back(std::move(e));
  }
  if (sc.controller.type == ControllerType::Plugin && sc.controller.library.empty()) {
    file.fail("controller", "library", "type = plugin needs the library's path");
  }
  if (sc.controller.type == ControllerType::Trajectory) {
    sc.trajectory = parse_points(file, "controller", sc.controller.waypoints);
    if (sc.trajectory.size() < 2)
      file.fail("controller", "waypoints", "give at least two 'x y' pairs");
  }
  for (const char* section : {"sonar", "infrared"}) {
    const auto& list =
        std::string(section) == "sonar" ? sc.sonar.angles_deg : sc.infrared.angles_deg;
    for (const auto& a : list) {
      char* end = nullptr;
      std::strtod(a.c_str(), &end);
      if (a.empty() || *end != '\0')
        file.fail(section, "angles_deg", "'" + a + "' is not an angle in degrees");
    }
  }
  for (const char* section : {"sonar", "infrared"}) {
    const auto& list = std::string(section) == "sonar" ? sc.sonar.poses : sc.infrared.poses;
    for (const auto& p : list) {
      std::istringstream in(p);
      double x = 0, y = 0, t = 0, height = 0;
      std::string rest;
      const bool pose = static_cast<bool>(in >> x >> y >> t);
      const bool with_height = pose && static_cast<bool>(in >> height);
      if (!pose || (with_height && (in >> rest)) || (!with_height && !in.eof())) {
        file.fail(section, "poses",
                  "'" + p + "' is not an 'x y theta_deg' or 'x y theta_deg height' pose");
      }
      if (with_height && !(height > 0))
        file.fail(section, "poses", "'" + p + "': the mount height must be above 0 m");
    }
  }
  for (const auto& s : sc.sensors()) {
    const char* section = s.kind == SR3_SONAR      ? "sonar"
                          : s.kind == SR3_INFRARED ? "infrared"
                                                   : "laser";
    try {
      s.validate(section);
    } catch (const hycar::InputError& e) {
      file.fail(section, e.where().key, e.problem());
    }
  }
  sc.faults = faults_from_file(file, sc.sensors(), sc.run.cycle_time);
  try {
    (void)Kinematics::create(sc.robot.kinematics_spec());
  } catch (const hycar::InputError& e) {
    // The kinematics speak in SI field names; the INI keys carry their units.
    const std::string& key = e.where().key;
    file.fail("robot",
              key == "model"      ? "kinematics"
              : key == "max_turn" ? "max_turn_deg"
                                  : key,
              e.problem());
  }
  return sc;
}

void Scenario::write(std::ostream& out) const {
  maps.write(out);
  out << "\n";
  RunOptions::schema().write(out, run);
  out << "\n";
  WorldOptions::schema().write(out, world);
  out << "\n";
  RobotOptions::schema().write(out, robot);
  out << "\n";
  SonarOptions::schema().write(out, sonar);
  out << "\n";
  InfraredOptions::schema().write(out, infrared);
  out << "\n";
  LaserOptions::schema().write(out, laser);
  out << "\n";
  ControllerOptions::schema().write(out, controller);
  for (const auto& o : obstacles) {
    ObstacleOptions opt;
    opt.shape = o.shape;
    opt.x = o.x;
    opt.y = o.y;
    opt.theta_deg = o.theta / kDeg;
    opt.length = o.length;
    opt.width = o.width;
    opt.radius = o.radius;
    for (const auto& p : o.waypoints) {
      std::ostringstream pair;
      pair.precision(17);
      pair << p.x << " " << p.y;
      opt.waypoints.push_back(pair.str());
    }
    opt.speed = o.speed;
    opt.cyclic = o.cyclic;
    opt.present = o.present;
    out << "\n";
    ObstacleOptions::schema().write(out, opt, "obstacle." + o.name);
  }
  int n = 0;
  for (const auto& e : events) {
    out << "\n";
    event_schema().write(out, e, "event." + std::to_string(n++));
  }
  write_faults(out, faults);
}

std::filesystem::path Scenario::resolve(const std::string& path) const {
  return hycar::resolve_data_path(std::filesystem::path(file).parent_path(), path);
}

}  // namespace simrob3d
