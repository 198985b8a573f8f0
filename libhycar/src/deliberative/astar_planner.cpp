#include "hycar/deliberative/astar_planner.h"

#include <chrono>

#include "hycar/deliberative/path_finishing.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

using Clock = std::chrono::steady_clock;

AstarPlanner::AstarPlanner(const PlannerOptions& options, std::shared_ptr<const PlanningMap> map)
    : map_(std::move(map)),
      shortcut_(options.shortcut),
      astar_(map_->grid().width(), map_->grid().height()) {}

Path AstarPlanner::plan(const PlanRequest& request) {
  const auto t0 = Clock::now();
  Path path;
  const ObstacleOverlay* overlay = request.overlay.get();
  path.reason = endpoint_problem(*map_, overlay, request.start, request.goal);
  if (!path.reason.empty())
    return path;
  const auto start = static_cast<std::uint32_t>(map_->cell_at(request.start));
  const auto goal = static_cast<std::uint32_t>(map_->cell_at(request.goal));
  const PlanningMap& map = *map_;
  const CellPath cells =
      astar_.search(start, goal, [&](std::uint32_t c) { return map.passable(c, overlay); });
  path.time.astar = elapsed_ms(t0);
  path.expanded_cells = static_cast<std::int64_t>(cells.expanded);
  if (cells.found) {
    path.found = true;
    path.cells = cells.cells;
    path.region_route = regions_along(map, cells.cells);
    std::vector<mrpt::math::TPoint2D> inner;
    for (std::size_t i = 1; i + 1 < cells.cells.size(); ++i)
      inner.push_back(map.cell_centre(cells.cells[i]));
    finish_path(map, overlay, shortcut_, request.start, request.goal, std::move(inner), path);
  }
  path.time.total = elapsed_ms(t0);
  if (!path.found)
    path.reason = no_path_reason(map, overlay, start, goal);
  return path;
}

}  // namespace hycar::deliberative
