#include "simrob3d/robot_info.h"

#include <cmath>

#include "simrob3d/scenario.h"

namespace simrob3d {

SR3_RobotInfo robot_info(const Scenario& sc, const std::vector<SR3_SensorInfo>& infos,
                         const std::string& config, std::uint64_t controller_seed, bool drawn) {
  SR3_RobotInfo robot{};
  robot.api_version = SR3_CONTROLLER_API_VERSION;
  robot.kinematics =
      sc.robot.kinematics == KinematicsModel::Ackermann ? SR3_ACKERMANN : SR3_DIFFERENTIAL;
  robot.length = sc.robot.length;
  robot.width = sc.robot.width;
  robot.wheelbase = sc.robot.wheelbase;
  robot.max_speed = sc.robot.max_speed;
  robot.max_turn = sc.robot.max_turn_deg * M_PI / 180;
  robot.cycle_time = sc.run.cycle_time;
  robot.seed = controller_seed;
  robot.sensor_count = static_cast<int32_t>(infos.size());
  robot.sensors = infos.data();
  robot.parameters = sc.controller.parameters.c_str();
  robot.config = config.c_str();
  robot.config_file = sc.file.c_str();
  robot.drawn = drawn ? 1 : 0;
  robot.max_acceleration = sc.robot.max_acceleration;
  return robot;
}

}  // namespace simrob3d
