#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "hycar/deliberative/crossing_distances.h"
#include "hycar/deliberative/global_planner.h"
#include "hycar/deliberative/grid_astar.h"
#include "hycar/deliberative/region_router.h"

namespace hycar::deliberative {

// HyCAR's planner (paper §2.1.5): a shortest-path search over the topological regions picks the
// regions to cross (RegionRouter); A* then searches only the cells of those regions, plus a
// margin around the portals of the route so that the path may cut a doorway's corner.
//
// The restricted A* takes its heuristic from the route: a cell in the route's i-th region is
// estimated at its grid distance to the i-th crossing point (precomputed, CrossingDistances)
// plus the route's grid length from there to the goal. That estimate follows the walls the
// route goes round, where the octile distance ignores them, so the search expands little more
// than the path itself instead of every cell closer than the detour. Where the best path leaves
// the route's crossing points (a wide portal, three regions meeting at one corner) the estimate
// is high by a few cells; it is weighted above 1 (route_heuristic_weight) so that such a bump
// does not send the search back over the whole octile plateau behind it. So the cell path is
// near-shortest rather than shortest; the shortcutting that follows removes the difference (the
// length ratio to A* on the whole grid is measured and tested).
//
// When the restricted search fails (an obstacle closes a portal or splits a region), the hop
// where it got stuck is dropped and the regions routed again, up to max_reroutes times; then the
// whole grid is searched. So it finds a path exactly when A* on the whole grid does.
class HierarchicalPlanner final : public GlobalPlanner {
 public:
  HierarchicalPlanner(const PlannerOptions& options, std::shared_ptr<const PlanningMap> map);
  PlannerType type() const override { return PlannerType::Hierarchical; }
  std::vector<std::uint32_t> last_expanded() const override { return astar_.expanded(); }

  // The cells the last restricted search was allowed to enter, for drawing the reduced grid.
  std::vector<std::uint32_t> last_reduced_cells() const;

 private:
  void search(const PlanRequest& request, const Endpoints& ends, Path& path) override;
  void mark_route(const RegionRoute& route, const mrpt::math::TPoint2D& goal);
  // A* over the route's cells, guided by the route (see above).
  CellPath restricted_search(const RegionRoute& route, const ObstacleOverlay* overlay,
                             std::uint32_t start, std::uint32_t goal);
  // The hop the failed search did not get past, or -1 when it cannot tell.
  int stuck_hop(const RegionRoute& route) const;

  PlannerOptions options_;
  RegionRouter router_;
  CrossingDistances distances_;
  GridAstar astar_;
  // Per portal, the cells within the margin of it (precomputed: the margin is a map property).
  std::vector<std::vector<std::uint32_t>> portal_margin_cells_;
  // Route stage of each region (its index on the route) or -1, and of margin cells outside the
  // route's regions (valid where margin_generation_ matches).
  std::vector<int> region_stage_;
  std::vector<std::uint32_t> margin_generation_of_;
  std::vector<std::uint16_t> margin_stage_;
  std::uint32_t margin_generation_ = 0;
  std::vector<int> last_route_regions_;
  // Per stage: the cell it heads for and the route's octile length after it (search units).
  std::vector<int> stage_x_, stage_y_;
  std::vector<int> stage_point_;  // the crossing point stage i heads for; -1 for the goal's
  std::vector<std::int64_t> stage_rest_;
  std::vector<const std::uint32_t*> own_field_;  // per stage: its crossing's field over its region
};

}  // namespace hycar::deliberative
