#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/config/schema_registry.h"
#include "hycar/maps/maps_config.h"
#include "simrob3d/fault.h"
#include "simrob3d/kinematics.h"
#include "simrob3d/model_import.h"
#include "simrob3d/range_sensor.h"
#include "simrob3d/world.h"

namespace simrob3d {

// How a run's cycles keep time with the wall clock: as fast as they compute (batch runs), or
// never ahead of it, so that simulated time is wall time for a controller with a clock of its own.
enum class Pace { None, Realtime };

// The run's video: none, top-down frames of the map (today's run.mp4), or the 3-D scene from a
// chase camera beside a fixed one.
enum class VideoMode { Off, TopDown, ThreeD };

// [run]
struct RunOptions {
  int cycles = 2700;
  double cycle_time = 0.1;
  int seed = 1;
  // End the run at the cycle the controller reports its task over (ABI version 4), rather than
  // at `cycles`: a mission's runs then take as long as the mission.
  bool stop_when_finished = true;
  Pace pace = Pace::None;
  // Also record the run as an MRPT rawlog (run.rawlog, with run_groundtruth.txt).
  bool rawlog = false;
  // Also write run.mp4: a frame every video_period_cycles cycles, played at video_fps.
  VideoMode video = VideoMode::Off;
  int video_period_cycles = 10;
  int video_fps = 20;
  // Also write drawing.txt: what the observers draw, every video_period_cycles cycles, for
  // hycar view to draw over the finished run.
  bool record_drawing = false;
  static const hycar::config::SectionSchema<RunOptions>& schema();
};

// [world]: the map the robot is given, and the world it really drives in.
struct WorldOptions {
  std::string map = "maps/trinity.dxf";
  std::string model = "";      // 3-D model of the world; "" extrudes world_dxf (or the map)
  std::string world_dxf = "";  // a modified blueprint for the world; "" is the map itself
  double model_metres_per_unit = 1.0;
  UpAxis model_up_axis = UpAxis::Z;
  double sensor_height = 0.10;
  double wall_height = 0.3;            // of a blueprint's walls, in the 3-D scene
  double model_max_memory_mib = 1024;  // what importing `model` may allocate
  static const hycar::config::SectionSchema<WorldOptions>& schema();
};

// [robot]
struct RobotOptions {
  KinematicsModel kinematics = KinematicsModel::Ackermann;
  double length = 0.08;
  double width = 0.06;
  double height = 0;            // 0: as high as its highest sensor
  double ground_clearance = 0;  // 0: a fifth of its height
  double wheelbase = 0.06;
  double max_speed = 0.2;
  double max_acceleration = 1.0;
  double max_turn_deg = 35.0;
  double command_noise = 0.01;
  double slip = 0.0;
  double encoder_noise = 0.10;
  double start_x = 2.25;
  double start_y = 1.14;
  double start_theta_deg = 90.0;
  static const hycar::config::SectionSchema<RobotOptions>& schema();
  // The body's band in a 3-D model world, from the floor: what it runs into lies between these.
  // A robot without sensors stands `bare` high.
  double body_top(const std::vector<RangeSensorSpec>& sensors, double bare) const;
  double body_bottom(const std::vector<RangeSensorSpec>& sensors, double bare) const;
  KinematicsSpec kinematics_spec() const;
};

// [sonar]: a ring of sonars (paper: 16, 30 degrees, 1-100 cm, 5 % noise).
struct SonarOptions {
  int count = 16;
  double mount_radius = 0.04;
  double aperture_deg = 30.0;
  double vertical_aperture_deg = 0;  // 0: aperture_deg, a round cone
  double mount_height = 0;           // 0: [world] sensor_height
  double min_range = 0.01;
  double max_range = 1.0;
  double noise = 0.05;
  int period_cycles = 1;
  std::vector<std::string> angles_deg = {};
  std::vector<std::string> poses = {};  // "x y theta_deg [height]" each; overrides the ring
  static const hycar::config::SectionSchema<SonarOptions>& schema();
};

// [infrared]: narrow beams, evenly around the robot.
struct InfraredOptions {
  int count = 0;
  double mount_radius = 0.04;
  double vertical_aperture_deg = 0;  // 0: a beam
  double mount_height = 0;           // 0: [world] sensor_height
  double min_range = 0.01;
  double max_range = 0.3;
  double noise = 0.02;
  int period_cycles = 1;
  std::vector<std::string> angles_deg = {};
  std::vector<std::string> poses = {};  // "x y theta_deg [height]" each; overrides the ring
  static const hycar::config::SectionSchema<InfraredOptions>& schema();
};

// [laser]: one scanner facing forward.
struct LaserOptions {
  int beams = 0;
  double aperture_deg = 180.0;
  double min_range = 0.02;
  double max_range = 4.0;
  double noise = 0.01;
  int period_cycles = 1;
  double x = 0, y = 0, theta_deg = 0;  // mounting pose on the robot
  double mount_height = 0;             // 0: [world] sensor_height
  static const hycar::config::SectionSchema<LaserOptions>& schema();
};

// [controller]: the built-in trajectory driver (plays the operator), a plug-in, or the HyCAR
// controller that the hycar program builds in (the simulator only hands it the robot).
enum class ControllerType { Trajectory, Plugin, Hycar };
struct ControllerOptions {
  ControllerType type = ControllerType::Trajectory;
  std::string library = "";
  std::string parameters = "";
  std::vector<std::string> waypoints = {};  // "x y" pairs, for the trajectory driver
  double speed = 0.1;
  static const hycar::config::SectionSchema<ControllerOptions>& schema();
};

// [obstacle.NAME]: read into an ObstacleSpec, whose heading is in radians and whose waypoints are
// points.
struct ObstacleOptions {
  ObstacleShape shape = ObstacleShape::Box;
  double x = 0, y = 0, theta_deg = 0;
  double length = 0.1, width = 0.1, radius = 0.05;
  std::vector<std::string> waypoints = {};
  double speed = 0.0;
  bool cyclic = true;
  bool present = true;
  static const hycar::config::SectionSchema<ObstacleOptions>& schema();
};
// [event.NAME]: read straight into the world's ObstacleEvent, which holds nothing else.
const hycar::config::SectionSchema<ObstacleEvent>& event_schema();

// A whole experiment as one INI file: maps, world, robot, sensors, obstacles, faults, controller.
struct Scenario {
  std::string file;
  std::string name;  // the file's stem: results go under results/<name>/
  hycar::maps::MapsConfig maps;
  RunOptions run;
  WorldOptions world;
  RobotOptions robot;
  SonarOptions sonar;
  InfraredOptions infrared;
  LaserOptions laser;
  ControllerOptions controller;
  std::vector<ObstacleSpec> obstacles;
  std::vector<ObstacleEvent> events;
  std::vector<FaultSpec> faults;                 // [fault.NAME]
  std::vector<mrpt::math::TPoint2D> trajectory;  // [controller] waypoints, parsed

  // Throws hycar::InputError naming the file, section and key for anything wrong; a section the
  // simulator does not know is refused.
  static Scenario load(const std::filesystem::path& path);
  // The simulator's sections of a file whose sections the caller has checked (a scenario that
  // also configures what rides along, such as the localizer).
  static Scenario from_file(const hycar::config::ConfigFile& file,
                            const std::filesystem::path& path);
  static void register_sections(hycar::config::SchemaRegistry& registry);
  void write(std::ostream& out) const;

  std::vector<RangeSensorSpec> sensors() const;
  // Paths in the scenario are relative to its file, then to the shipped data directory.
  std::filesystem::path resolve(const std::string& path) const;
};

}  // namespace simrob3d
