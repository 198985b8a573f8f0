#pragma once

#include <vector>

#include "hycar/core/command.h"
#include "hycar/core/robot_model.h"
#include "hycar/core/sensor_frame.h"
#include "simrob3d/controller_api.h"

// The one place where the controller ABI's SR3_* structs meet HyCAR's own types. Both the
// built-in HyCAR controller and libhycar_controller.so convert through these functions, so the
// two see the same robot and frames bit for bit.
namespace hycar::abi {

// The controller ABI's sensor frame in HyCAR's own terms; the readings are copied, so the result
// outlives the host's call.
SensorFrame frame_from_abi(const SR3_SensorFrame& frame);

// The robot as the host describes it, its mounts as mounts_from_abi gives them.
RobotModel robot_from_abi(const SR3_RobotInfo& robot);

// The sensors' mounts in the host's order. A laser becomes one mount per beam, spread evenly
// over its aperture (first beam at -aperture/2), as the ABI defines it; sonars keep their cone.
std::vector<SensorMount> mounts_from_abi(const SR3_SensorInfo* sensors, int count);

inline SR3_Command command_to_abi(const Command& c) {
  return {c.speed, c.turn};
}

}  // namespace hycar::abi
