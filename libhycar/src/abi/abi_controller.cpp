#include "hycar/abi/abi_controller.h"

#include <filesystem>

#include "hycar/abi/abi_frame.h"
#include "hycar/config/config_file.h"

namespace hycar::abi {

namespace {

controller::HycarConfig config_from_abi(const SR3_RobotInfo& robot) {
  const bool v3 = robot.api_version >= 3 && robot.config_file != nullptr;
  const std::string file = v3 ? robot.config_file : "";
  const std::string text = robot.api_version >= 2 && robot.config != nullptr ? robot.config : "";
  const auto config = config::ConfigFile::from_text(text, file.empty() ? "<host config>" : file);
  auto c = controller::HycarConfig::load(config, std::filesystem::path(file).parent_path());
  c.derive(robot_from_abi(robot));
  return c;
}

// A host older than version 5 has no `drawn` field in its struct, and never asks for a drawing.
bool drawn_by(const SR3_RobotInfo& robot) {
  return robot.api_version >= 5 && robot.drawn != 0;
}

}  // namespace

AbiController::AbiController(const SR3_RobotInfo& robot)
    : brain_(std::make_unique<controller::HycarController>(
          robot_from_abi(robot), config_from_abi(robot), robot.seed, drawn_by(robot))),
      header_(controller::HycarController::telemetry_header()) {}

SR3_Command AbiController::step(const SR3_SensorFrame& frame) {
  const Command command = brain_->step(frame_from_abi(frame));
  telemetry_ = brain_->telemetry();
  return command_to_abi(command);
}

const std::string& AbiController::drawing() {
  drawing_ = brain_->drawing().text();
  return drawing_;
}

}  // namespace hycar::abi
