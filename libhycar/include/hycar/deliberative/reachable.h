#pragma once

#include <mrpt/math/TPoint2D.h>

#include <cstdint>
#include <vector>

#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

// The cells of the configuration space a robot at `from` can reach on the map as it is (no
// overlay), 8-connected: 1 for reached, 0 for the rest. All 0 when `from` is not free.
std::vector<std::uint8_t> reachable_cells(const PlanningMap& map, const mrpt::math::TPoint2D& from);

}  // namespace hycar::deliberative
