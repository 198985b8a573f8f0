#pragma once

#include <mrpt/math/TPoint2D.h>

#include <cstdint>
#include <vector>

#include "hycar/deliberative/planner_options.h"

namespace hycar::deliberative {

class PlanningMap;

// One step of a region route: through which portals it leaves one region for the next.
struct RouteHop {
  int from_region = 0;
  int to_region = 0;
  std::vector<int> portals;       // portal ids (PlanningMap::portals()); all open ones of the edge
                                  // for centroid costing, the one crossed for portal costing
  mrpt::math::TPoint2D crossing;  // where the route expects to cross (a portal point or the
                                  // first open portal's midpoint)
  int point = -1;                 // the crossing point's id (route_cost = portals), else -1
};

struct RegionRoute {
  bool found = false;
  std::vector<int> regions;  // start's region first, goal's last
  std::vector<RouteHop> hops;
  double cost = 0;  // m, by the router's own measure
};

// The first planning phase (paper §2.1.5): Dijkstra over the topological regions, from the
// start's region to the goal's, through open portals only.
//
// With RouteCost::Centroids the edge weights are the topology's own (centroid -> portal midpoint
// -> centroid). With RouteCost::Portals the graph's nodes are crossing points along the portals
// (one per side, so that a route really crosses each portal it uses) and the costs are straight
// lines between the start, those points and the goal. Regions are nearly convex, so this is
// close to the length a path through that sequence of regions will have, where centroid
// weights misjudge large rooms and ignore where in its region the start or goal lies. That
// graph is searched with Dijkstra's algorithm ordered by the straight line to the goal (A*):
// the same route, found after settling a fraction of the nodes of a large building.
class RegionRouter {
 public:
  RegionRouter(const PlanningMap& map, RouteCost cost, double point_spacing);

  // The crossing points along the portals, and the portal each lies on.
  const std::vector<mrpt::math::TPoint2D>& points() const { return points_; }
  int portal_of_point(int point) const { return point_portal_[static_cast<std::size_t>(point)]; }

  // `open[p]` says whether portal p may be used.
  RegionRoute route(const mrpt::math::TPoint2D& start, int start_region,
                    const mrpt::math::TPoint2D& goal, int goal_region,
                    const std::vector<std::uint8_t>& open) const;

 private:
  RegionRoute by_centroids(int start_region, int goal_region,
                           const std::vector<std::uint8_t>& open) const;
  RegionRoute by_portals(const mrpt::math::TPoint2D& start, int start_region,
                         const mrpt::math::TPoint2D& goal, int goal_region,
                         const std::vector<std::uint8_t>& open) const;

  const PlanningMap& map_;
  RouteCost cost_;
  // Crossing points of each portal, and the portal each point belongs to.
  std::vector<mrpt::math::TPoint2D> points_;
  std::vector<int> point_portal_;
  std::vector<std::vector<int>> portal_points_;
};

}  // namespace hycar::deliberative
