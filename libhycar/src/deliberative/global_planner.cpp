#include "hycar/deliberative/global_planner.h"

#include "hycar/deliberative/astar_planner.h"
#include "hycar/deliberative/hierarchical_planner.h"
#include "hycar/deliberative/mrpt_planner.h"
#include "hycar/deliberative/path_finishing.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

Path GlobalPlanner::plan(const PlanRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  Path path;
  const ObstacleOverlay* overlay = request.overlay.get();
  path.reason = endpoint_problem(*map_, overlay, request.start, request.goal);
  if (!path.reason.empty())
    return path;
  const Endpoints ends{static_cast<std::uint32_t>(map_->cell_at(request.start)),
                       static_cast<std::uint32_t>(map_->cell_at(request.goal))};
  search(request, ends, path);
  path.time.total = elapsed_ms(t0);
  if (!path.found)
    path.reason = no_path_reason(*map_, overlay, ends.start, ends.goal);
  return path;
}

void GlobalPlanner::adopt_cells(const PlanRequest& request, std::vector<std::uint32_t> cells,
                                Path& path) const {
  std::vector<mrpt::math::TPoint2D> inner;
  for (std::size_t i = 1; i + 1 < cells.size(); ++i)
    inner.push_back(map_->cell_centre(cells[i]));
  path.found = true;
  path.cells = std::move(cells);
  finish_path(*map_, request.overlay.get(), shortcut_, request.start, request.goal,
              std::move(inner), path);
}

std::unique_ptr<GlobalPlanner> GlobalPlanner::create(const PlannerOptions& options,
                                                     std::shared_ptr<const PlanningMap> map) {
  switch (options.type) {
    case PlannerType::Hierarchical:
      return std::make_unique<HierarchicalPlanner>(options, std::move(map));
    case PlannerType::Astar:
      return std::make_unique<AstarPlanner>(options, std::move(map));
    case PlannerType::Mrpt:
      return std::make_unique<MrptPlanner>(options, std::move(map));
  }
  return nullptr;
}

}  // namespace hycar::deliberative
