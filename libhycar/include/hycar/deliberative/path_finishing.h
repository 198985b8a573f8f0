#pragma once

#include <mrpt/math/TPoint2D.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "hycar/deliberative/path.h"

namespace hycar::deliberative {

class ObstacleOverlay;
class PlanningMap;

// Milliseconds since t0: the unit of every PlanTimes field.
inline double elapsed_ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// What all planners do after their search: the cell path becomes points (the exact start, the
// cell centres, the exact goal), shortcut when asked, then measured. Fills waypoints, length,
// clearance and turns, and times it as the smoothing phase.
void finish_path(const PlanningMap& map, const ObstacleOverlay* overlay, bool shortcut,
                 const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal,
                 std::vector<mrpt::math::TPoint2D> inner, Path& path);

// The regions a cell path passes through, in order, each once per visit.
std::vector<int> regions_along(const PlanningMap& map, const std::vector<std::uint32_t>& cells);

// One line on why no path joins start and goal: which regions the start cannot reach. Costs a
// flood fill of the grid, so it is for failures only.
std::string no_path_reason(const PlanningMap& map, const ObstacleOverlay* overlay,
                           std::uint32_t start_cell, std::uint32_t goal_cell);

// Checks that start and goal lie on passable cells; returns the reason when one does not.
std::string endpoint_problem(const PlanningMap& map, const ObstacleOverlay* overlay,
                             const mrpt::math::TPoint2D& start, const mrpt::math::TPoint2D& goal);

}  // namespace hycar::deliberative
