#include "hycar/deliberative/astar_planner.h"

#include <chrono>

#include "hycar/deliberative/path_finishing.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

using Clock = std::chrono::steady_clock;

AstarPlanner::AstarPlanner(const PlannerOptions& options, std::shared_ptr<const PlanningMap> map)
    : GlobalPlanner(std::move(map), options.shortcut),
      astar_(map_->grid().width(), map_->grid().height()) {}

void AstarPlanner::search(const PlanRequest& request, const Endpoints& ends, Path& path) {
  const auto t0 = Clock::now();
  const ObstacleOverlay* overlay = request.overlay.get();
  const PlanningMap& map = *map_;
  CellPath cells = astar_.search(ends.start, ends.goal,
                                 [&](std::uint32_t c) { return map.passable(c, overlay); });
  path.time.astar = elapsed_ms(t0);
  path.expanded_cells = static_cast<std::int64_t>(cells.expanded);
  if (cells.found) {
    path.region_route = regions_along(map, cells.cells);
    adopt_cells(request, std::move(cells.cells), path);
  }
}

}  // namespace hycar::deliberative
