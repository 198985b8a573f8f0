#pragma once

#include <mrpt/math/TPoint2D.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hycar/deliberative/path.h"

namespace hycar::deliberative {

class ObstacleOverlay;
class PlanningMap;

// One planner's answer, as it goes into plan.json and plan.png.
struct PlanRecord {
  std::string planner;
  Path path;
  std::vector<std::uint32_t> reduced_cells;  // the restricted search's cells (hierarchical)
  std::vector<std::uint32_t> expanded;       // the cells the final search expanded
};

// The fields of a plan: planner, found, length_m, waypoints, region_route, expanded_cells,
// min_clearance_m, time_ms {dijkstra, reduced_grid, astar, smoothing, total} and the rest.
// `robot_min_radius_m` > 0 adds whether the corners suit a car-like robot.
nlohmann::json plan_json(const PlanRecord& record, double robot_min_radius_m);

// The grid, the route's regions shaded, the reduced grid's outline, the overlay's obstacles and
// every record's path (the first one drawn last, on top), with start and goal.
void save_plan_png(const PlanningMap& map, const ObstacleOverlay* overlay,
                   const std::vector<PlanRecord>& records, const mrpt::math::TPoint2D& start,
                   const mrpt::math::TPoint2D& goal, const std::filesystem::path& file);

}  // namespace hycar::deliberative
