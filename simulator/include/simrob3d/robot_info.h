#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "simrob3d/controller_api.h"

namespace simrob3d {

struct Scenario;

// What a controller is told of the robot and of the run when it starts: the scenario's robot
// and sensors, its configuration text, its seed and whether the host draws its frames (a video
// is recorded). The result points into `sc`, `infos` and `config`, which must outlive the
// controller's start().
SR3_RobotInfo robot_info(const Scenario& sc, const std::vector<SR3_SensorInfo>& infos,
                         const std::string& config, std::uint64_t controller_seed, bool drawn);

}  // namespace simrob3d
