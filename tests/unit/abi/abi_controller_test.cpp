// The HyCAR controller behind the ABI prepares its drawing (ABI version 5) only for a host that
// says it will draw the run: any other pays nothing for the particles and gets none.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/abi/abi_controller.h"
#include "hycar/controller/controller_drawing.h"
#include "hycar/experiment/experiment_scenario.h"
#include "simrob3d/robot_info.h"
#include "support/paths.h"

using hycar::controller::ControllerDrawing;

namespace {

// The tour's robot as the simulator describes it, started with `drawn` by a host of `version`,
// and the drawing after its first step (every sonar reading 0.3 m).
ControllerDrawing first_drawing(uint32_t version, int32_t drawn) {
  const auto sc = hycar::experiment::ExperimentScenario::load(hycar::test::kSourceDir /
                                                              "config/navigation/trinity-tour.ini");
  std::vector<SR3_SensorInfo> sensors;
  for (const auto& s : sc.sim.sensors())
    sensors.push_back(s.info());
  std::ostringstream config;
  sc.write(config);
  const std::string text = config.str();
  SR3_RobotInfo robot = simrob3d::robot_info(sc.sim, sensors, text, 7, drawn != 0);
  robot.api_version = version;
  robot.drawn = drawn;
  hycar::abi::AbiController controller(robot);
  std::vector<SR3_Reading> readings;
  for (const auto& s : sensors)
    readings.push_back({s.id, 0, 0.3});
  SR3_SensorFrame frame{};
  frame.reading_count = static_cast<int32_t>(readings.size());
  frame.readings = readings.data();
  controller.step(frame);
  return ControllerDrawing::read(controller.drawing());
}

}  // namespace

TEST_CASE("ABI controller: a host that draws the run gets a subsample of the particles",
          "[abi][video]") {
  const auto sc = hycar::experiment::ExperimentScenario::load(hycar::test::kSourceDir /
                                                              "config/navigation/trinity-tour.ini");
  const ControllerDrawing drawing = first_drawing(SR3_CONTROLLER_API_VERSION, 1);
  // Every 4th of the tour's 1000 particles, drawn round the known start.
  REQUIRE(drawing.particles.size() == 250);
  for (const auto& p : drawing.particles)
    CHECK(std::hypot(p.x - sc.sim.robot.start_x, p.y - sc.sim.robot.start_y) < 0.2);
  // The same seed and frame, the same drawing.
  const ControllerDrawing again = first_drawing(SR3_CONTROLLER_API_VERSION, 1);
  REQUIRE(again.particles.size() == drawing.particles.size());
  for (std::size_t i = 0; i < drawing.particles.size(); ++i) {
    CHECK(again.particles[i].x == drawing.particles[i].x);
    CHECK(again.particles[i].y == drawing.particles[i].y);
  }
}

TEST_CASE("ABI controller: no particles for a host that does not draw, or predates drawings",
          "[abi][video]") {
  CHECK(first_drawing(SR3_CONTROLLER_API_VERSION, 0).particles.empty());
  // A version 4 host's struct ends before `drawn`: whatever lies there is not read.
  CHECK(first_drawing(4, 1).particles.empty());
}
