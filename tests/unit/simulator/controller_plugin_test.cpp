#include "simrob3d/controller_plugin.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hycar/core/input_error.h"
#include "simrob3d/controller.h"
#include "simrob3d/controller_api.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using simrob3d::ControllerError;
using simrob3d::ControllerPlugin;

namespace {

fs::path plugin(const std::string& name) {
  return fs::path(HYCAR_PLUGIN_DIR) / ("lib" + name + ".so");
}

// The paper's robot (§3): 6 x 8 cm, Ackermann, 16 sonars every 22.5 degrees with 30-degree
// cones reading 1 to 100 cm.
struct PaperRobot {
  std::vector<SR3_SensorInfo> sensors;
  SR3_RobotInfo info{};
  std::string parameters = "distance=0.10 speed=0.1";

  explicit PaperRobot(SR3_Kinematics kinematics = SR3_ACKERMANN) {
    for (int i = 0; i < 16; ++i) {
      // 0..2pi, as the simulator's sonar ring numbers them
      const double angle = 2 * std::numbers::pi * i / 16;
      sensors.push_back({.id = i,
                         .kind = SR3_SONAR,
                         .x = 0.03 * std::cos(angle),
                         .y = 0.03 * std::sin(angle),
                         .theta = angle,
                         .aperture = 30.0 * std::numbers::pi / 180.0,
                         .min_range = 0.01,
                         .max_range = 1.0,
                         .beams = 1});
    }
    info.api_version = SR3_CONTROLLER_API_VERSION;
    info.kinematics = kinematics;
    info.length = 0.08;
    info.width = 0.06;
    info.wheelbase = 0.06;
    info.max_speed = 0.2;
    info.max_turn = kinematics == SR3_ACKERMANN ? 0.6 : 2.0;
    info.cycle_time = 0.01;
    info.seed = 42;
  }

  const SR3_RobotInfo& describe() {
    info.sensor_count = static_cast<int32_t>(sensors.size());
    info.sensors = sensors.data();
    info.parameters = parameters.c_str();
    return info;
  }
};

struct Segment {
  double x0, y0, x1, y1;
};

// Distance along a ray from (ox, oy) in direction a to the segment, if it hits.
std::optional<double> hit(double ox, double oy, double a, const Segment& s) {
  const double dx = std::cos(a), dy = std::sin(a);
  const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
  const double denom = dx * ey - dy * ex;
  if (std::abs(denom) < 1e-12)
    return std::nullopt;
  const double t = ((s.x0 - ox) * ey - (s.y0 - oy) * ex) / denom;
  const double u = ((s.x0 - ox) * dy - (s.y0 - oy) * dx) / denom;
  if (t < 0 || u < 0 || u > 1)
    return std::nullopt;
  return t;
}

// What the sonars read with the robot at the origin, facing +x, among `walls`: the nearest echo
// inside each cone (the simulator's sonar model, without noise), max range when none.
struct Scene {
  std::vector<SR3_Reading> readings;
  SR3_SensorFrame frame{};

  Scene(const PaperRobot& robot, const std::vector<Segment>& walls, uint64_t cycle = 1) {
    for (const auto& s : robot.sensors) {
      double range = s.max_range;
      constexpr int kRays = 121;
      for (int k = 0; k < kRays; ++k) {
        const double a = s.theta - s.aperture / 2 + s.aperture * k / (kRays - 1);
        for (const auto& w : walls) {
          if (auto t = hit(s.x, s.y, a, w))
            range = std::min(range, *t);
        }
      }
      readings.push_back({s.id, 0, std::clamp(range, s.min_range, s.max_range)});
    }
    frame.cycle = cycle;
    frame.time = 0.01 * static_cast<double>(cycle);
    frame.reading_count = static_cast<int32_t>(readings.size());
    frame.readings = readings.data();
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
};

Segment right_wall(double distance) {
  return {-2.0, -distance, 2.0, -distance};
}
Segment front_wall(double ahead) {
  return {ahead, -2.0, ahead, 2.0};
}

std::unique_ptr<ControllerPlugin> started(PaperRobot& robot) {
  auto controller = ControllerPlugin::load(plugin("wall_follower"));
  controller->start(robot.describe());
  return controller;
}

std::string refusal(const fs::path& library) {
  try {
    ControllerPlugin::load(library);
  } catch (const hycar::InputError& e) {
    return e.what();
  }
  FAIL("no hycar::InputError for " << library);
  return {};
}

}  // namespace

TEST_CASE("The wall follower holds a wall at its target distance", "[simulator][plugin]") {
  PaperRobot robot;
  auto controller = started(robot);
  Scene scene(robot, {right_wall(0.10)});
  const SR3_Command c = controller->step(scene.frame);
  CHECK(c.speed > 0.05);
  CHECK(c.speed <= 0.1);
  CHECK(std::abs(c.turn) < 0.02);
  CHECK(controller->name() == plugin("wall_follower").string());
  CHECK(controller->path() == plugin("wall_follower"));
}

TEST_CASE("The wall follower steers left when the wall is too close", "[simulator][plugin]") {
  PaperRobot robot;
  auto controller = started(robot);
  Scene scene(robot, {right_wall(0.05)});
  const SR3_Command c = controller->step(scene.frame);
  CHECK(c.speed > 0);
  CHECK(c.turn > 0.05);
  CHECK(c.turn <= 0.6);
}

TEST_CASE("The wall follower steers right towards a wall that is too far", "[simulator][plugin]") {
  PaperRobot robot;
  auto controller = started(robot);
  Scene scene(robot, {right_wall(0.20)});
  CHECK(controller->step(scene.frame).turn < -0.05);
}

TEST_CASE("The wall follower turns left and slows for an obstacle in front",
          "[simulator][plugin]") {
  PaperRobot robot;
  auto controller = started(robot);
  Scene open(robot, {right_wall(0.10)});
  const SR3_Command cruising = controller->step(open.frame);

  Scene corner(robot, {right_wall(0.10), front_wall(0.20)}, 2);
  const SR3_Command turning = controller->step(corner.frame);
  CHECK(turning.turn > 0.1);
  CHECK(turning.speed < cruising.speed);

  // About to touch it: an Ackermann robot cannot turn on the spot, so it stops going forward.
  Scene blocked(robot, {right_wall(0.10), front_wall(0.06)}, 3);
  CHECK(controller->step(blocked.frame).speed <= 0);
}

TEST_CASE("The wall follower drives a differential robot with turn rates", "[simulator][plugin]") {
  PaperRobot robot(SR3_DIFFERENTIAL);
  auto controller = started(robot);
  Scene close(robot, {right_wall(0.05)});
  const SR3_Command away = controller->step(close.frame);
  CHECK(away.speed > 0);
  CHECK(away.turn > 0);
  CHECK(away.turn <= 2.0);

  Scene blocked(robot, {right_wall(0.10), front_wall(0.06)}, 2);
  const SR3_Command spin = controller->step(blocked.frame);
  CHECK(spin.speed == 0);
  CHECK(spin.turn == 2.0);
}

TEST_CASE("The wall follower gives identical commands for identical frames",
          "[simulator][plugin]") {
  PaperRobot robot;
  auto first = started(robot);
  auto second = started(robot);
  for (int cycle = 1; cycle <= 40; ++cycle) {
    const double distance = 0.04 + 0.005 * cycle;
    Scene scene(robot, {right_wall(distance), front_wall(1.2 - 0.025 * cycle)},
                static_cast<uint64_t>(cycle));
    const SR3_Command a = first->step(scene.frame);
    const SR3_Command b = second->step(scene.frame);
    CHECK(a.speed == b.speed);
    CHECK(a.turn == b.turn);
  }
  Scene steady(robot, {right_wall(0.12)}, 41);
  const SR3_Command once = first->step(steady.frame);
  const SR3_Command twice = first->step(steady.frame);
  CHECK(once.speed == twice.speed);
  CHECK(once.turn == twice.turn);
}

TEST_CASE("A controller that refuses its parameters is refused with the library named",
          "[simulator][plugin]") {
  PaperRobot robot;
  robot.parameters = "distance=abc";
  auto controller = ControllerPlugin::load(plugin("wall_follower"));
  try {
    controller->start(robot.describe());
    FAIL("bad parameters accepted");
  } catch (const hycar::InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains(plugin("wall_follower").string()));
    CHECK_THAT(e.what(), Catch::Contains("refused to start"));
    // Version 2: the controller's own reason, on the same line.
    CHECK_THAT(e.what(), Catch::Contains("distance must be a positive number, got \"abc\""));
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
}

TEST_CASE("A controller failing at run time raises ControllerError with the cycle",
          "[simulator][plugin]") {
  PaperRobot robot;
  auto controller = started(robot);
  // A sensor the robot never declared: the wall follower reports it with status 2.
  const SR3_Reading stray{99, 0, 0.5};
  SR3_SensorFrame frame{};
  frame.cycle = 7;
  frame.reading_count = 1;
  frame.readings = &stray;
  try {
    controller->step(frame);
    FAIL("the failure was not reported");
  } catch (const ControllerError& e) {
    CHECK(e.cycle() == 7);
    CHECK(std::string(e.what()) ==
          "controller " + plugin("wall_follower").string() + " failed at cycle 7 (returned 2)");
  }
}

TEST_CASE("A controller plug-in is stepped only after start and survives a move",
          "[simulator][plugin]") {
  PaperRobot robot;
  auto loaded = ControllerPlugin::load(plugin("wall_follower"));
  Scene scene(robot, {right_wall(0.10)});
  CHECK_THROWS_AS(loaded->step(scene.frame), std::logic_error);

  loaded->start(robot.describe());
  ControllerPlugin moved(std::move(*loaded));
  CHECK(moved.step(scene.frame).speed > 0);
  CHECK(moved.path() == plugin("wall_follower"));
  CHECK_THROWS_AS(loaded->step(scene.frame), std::logic_error);

  // Restarting replaces the instance instead of leaking it.
  moved.start(robot.describe());
  CHECK(moved.step(scene.frame).speed > 0);
}

TEST_CASE("Missing controller libraries are refused", "[simulator][plugin]") {
  hycar::test::TempDir dir;
  const fs::path missing = dir.file("libnothing.so");
  const std::string message = refusal(missing);
  CHECK_THAT(message, Catch::Contains(missing.string()));
  CHECK_THAT(message, Catch::Contains("not found"));
}

TEST_CASE("A file that is not a shared library is refused", "[simulator][plugin]") {
  hycar::test::TempDir dir;
  const fs::path fake = dir.file("libfake.so");
  std::ofstream(fake) << "this is a text file, not ELF\n";
  const std::string message = refusal(fake);
  CHECK_THAT(message, Catch::Contains(fake.string()));
  CHECK_THAT(message, Catch::Contains("not a loadable shared library"));
  CHECK(message.find('\n') == std::string::npos);
}

TEST_CASE("A controller built for another ABI version is refused", "[simulator][plugin]") {
  const fs::path library = plugin("test_wrong_abi");
  const std::string message = refusal(library);
  CHECK_THAT(message, Catch::Contains(library.string()));
  CHECK_THAT(message, Catch::Contains("999"));
  CHECK_THAT(message, Catch::Contains("needs " + std::to_string(SR3_CONTROLLER_API_MIN_VERSION) +
                                      " to " + std::to_string(SR3_CONTROLLER_API_VERSION)));
}

TEST_CASE("A controller without a step function is refused", "[simulator][plugin]") {
  const fs::path library = plugin("test_missing_step");
  const std::string message = refusal(library);
  CHECK_THAT(message, Catch::Contains(library.string()));
  CHECK_THAT(message, Catch::Contains("missing entry point sr3_controller_step"));
}

TEST_CASE("A controller built for ABI version 1 still loads and runs", "[simulator][plugin]") {
  PaperRobot robot;
  auto controller = ControllerPlugin::load(plugin("test_v1_stop"));
  CHECK(controller->api_version() == 1);
  controller->start(robot.describe());
  SR3_SensorFrame frame{};
  const SR3_Command command = controller->step(frame);
  CHECK(command.speed == 0.0);
  CHECK(command.turn == 0.0);
}

TEST_CASE("A controller without the drawing entry point, or older than version 5, draws nothing",
          "[simulator][plugin]") {
  PaperRobot robot;
  SR3_RobotInfo info = robot.describe();
  info.drawn = 1;
  // The wall follower speaks version 5 but shows nothing of itself; the stopper is version 1.
  for (const char* name : {"wall_follower", "test_v1_stop"}) {
    INFO(name);
    auto controller = ControllerPlugin::load(plugin(name));
    controller->start(info);
    Scene scene(robot, {right_wall(0.10)});
    controller->step(scene.frame);
    CHECK(controller->drawing().empty());
  }
}

TEST_CASE("A version 2 controller receives the configuration and says why it refuses",
          "[simulator][plugin]") {
  PaperRobot robot;
  SR3_RobotInfo info = robot.describe();
  info.config = "[run]\ncycles = 5\n";
  auto controller = ControllerPlugin::load(plugin("test_v2_config"));
  CHECK(controller->api_version() == SR3_CONTROLLER_API_VERSION);
  try {
    controller->start(info);
    FAIL("the refusal was not reported");
  } catch (const hycar::InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains(plugin("test_v2_config").string()) &&
                             Catch::Contains("configuration starts with \"[run]\""));
  }
  // No configuration at all reads as empty.
  info.config = nullptr;
  CHECK_THROWS_WITH(controller->start(info), Catch::Contains("configuration starts with \"\""));
}
