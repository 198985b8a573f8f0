#pragma once

#include <mrpt/math/TPoint2D.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hycar::deliberative {

// Where a plan's time went, in milliseconds of wall time. The phases a planner does not have
// stay 0; `total` is the planner call as a whole.
struct PlanTimes {
  double dijkstra = 0;      // region route, re-routes included
  double reduced_grid = 0;  // marking the cells the restricted search may enter
  double astar = 0;         // grid search, fallbacks included (MRPT's wavefront for `mrpt`)
  double smoothing = 0;     // line-of-sight shortcutting and the path's measures
  double total = 0;
};

// A plan as the deliberative layer publishes it (paper §2.1.5): points in the polygon map's
// frame (m), from the start to the goal.
struct Path {
  bool found = false;
  std::vector<mrpt::math::TPoint2D> waypoints;  // after shortcutting; start first, goal last
  std::vector<std::uint32_t> cells;             // the search's cell path, before shortcutting
  std::vector<int> region_route;                // region ids from the start's to the goal's
  std::int64_t expanded_cells = -1;             // -1 when the planner cannot say (MRPT)
  double length_m = 0;                          // of the waypoints
  double min_clearance_m = 0;                   // smallest distance from the path to a wall
  double sharpest_turn_deg = 0;                 // largest heading change at a waypoint
  double tightest_radius_m = 0;                 // smallest turning radius the corners allow
  int reroutes = 0;                             // portals dropped after a restricted search failed
  bool whole_grid_fallback = false;             // the restricted searches all failed
  PlanTimes time;
  std::string reason;  // why there is no path, when found is false
};

}  // namespace hycar::deliberative
