#pragma once

#include "hycar/core/sensor_frame.h"

namespace hycar {

// Odometry increments as SE(2) transforms (MRPT's CPose2D composition), heading wrapped to
// (-pi, pi]. An increment from the first frame on is the dead-reckoned pose in the odometry frame.

// `first` followed by `second` (given in the frame `first` ends at), as one increment.
Odometry compose(const Odometry& first, const Odometry& second);
// The increment that takes `from` to `to`, both from the same origin: compose(from, result) = to.
Odometry between(const Odometry& from, const Odometry& to);

}  // namespace hycar
