#pragma once

#include "hycar/core/sensor_frame.h"
#include "simrob3d/controller_api.h"

namespace hycar::experiment {

// The controller ABI's sensor frame in HyCAR's own terms; the readings are copied, so the result
// outlives the host's call.
SensorFrame frame_from_abi(const SR3_SensorFrame& frame);

}  // namespace hycar::experiment
