#pragma once

#include <mrpt/math/TPoint2D.h>

#include <vector>

namespace hycar::deliberative {

class ObstacleOverlay;
class PlanningMap;

// Whether the straight segment a-b stays in passable cells: every cell it passes through, corner
// touches included, must be free in configuration space and clear of the overlay.
bool segment_clear(const PlanningMap& map, const ObstacleOverlay* overlay,
                   const mrpt::math::TPoint2D& a, const mrpt::math::TPoint2D& b);

// Line-of-sight shortcutting: from each kept point, the path jumps to the last point it can see
// without interruption, so a cell staircase becomes the few straight legs the configuration
// space allows. The first and last points are kept.
std::vector<mrpt::math::TPoint2D> shortcut(const PlanningMap& map, const ObstacleOverlay* overlay,
                                           const std::vector<mrpt::math::TPoint2D>& points);

struct PathMeasures {
  double length_m = 0;
  double min_clearance_m = 0;    // smallest distance from the polyline to a wall
  double sharpest_turn_deg = 0;  // largest heading change at an inner waypoint
  // Smallest radius among the arcs that round each corner inside half of each adjacent leg:
  // what a car-like robot must be able to turn. Infinite for a straight path.
  double tightest_radius_m = 0;
};

PathMeasures measure(const PlanningMap& map, const std::vector<mrpt::math::TPoint2D>& waypoints);

}  // namespace hycar::deliberative
