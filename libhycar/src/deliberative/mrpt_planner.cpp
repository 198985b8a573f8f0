#include "hycar/deliberative/mrpt_planner.h"

#include <mrpt/poses/CPose2D.h>

#include <chrono>
#include <deque>

#include "hycar/deliberative/path_finishing.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

using Clock = std::chrono::steady_clock;

MrptPlanner::MrptPlanner(const PlannerOptions& options, std::shared_ptr<const PlanningMap> map)
    : GlobalPlanner(std::move(map), options.shortcut) {
  // The grid handed over is already the configuration space: growing it again would shrink
  // free space below what the other planners search.
  planner_.robotRadius = 0;
  // Every cell of the wavefront's path, so that the same shortcutting decides the waypoints.
  planner_.minStepInReturnedPath = static_cast<float>(map_->grid().resolution());
}

double MrptPlanner::sync_grid(const std::shared_ptr<const ObstacleOverlay>& overlay) {
  const std::uint64_t version = overlay ? overlay->version() : 0;
  if (grid_ready_ && grid_overlay_ == overlay && grid_version_ == version)
    return 0;
  const auto t0 = Clock::now();
  grid_ = map_->grid().to_mrpt(true);
  if (overlay) {
    const maps::GridMap& g = map_->grid();
    for (int cy = 0; cy < g.height(); ++cy) {
      for (int cx = 0; cx < g.width(); ++cx) {
        if (overlay->blocks(g.index(cx, cy)))
          grid_.setCell(cx, cy, 0.0f);
      }
    }
  }
  grid_overlay_ = overlay;
  grid_version_ = version;
  grid_ready_ = true;
  return elapsed_ms(t0);
}

void MrptPlanner::search(const PlanRequest& request, const Endpoints&, Path& path) {
  const ObstacleOverlay* overlay = request.overlay.get();
  path.time.reduced_grid = sync_grid(request.overlay);
  const auto ta = Clock::now();
  std::deque<mrpt::math::TPoint2D> points;
  bool not_found = true;
  planner_.computePath(grid_, mrpt::poses::CPose2D(request.start.x, request.start.y, 0),
                       mrpt::poses::CPose2D(request.goal.x, request.goal.y, 0), points, not_found);
  path.time.astar = elapsed_ms(ta);
  const PlanningMap& map = *map_;
  if (!not_found) {
    path.found = true;
    for (const auto& p : points) {
      const std::int64_t c = map.cell_at(p);
      if (c >= 0 && (path.cells.empty() || path.cells.back() != static_cast<std::uint32_t>(c)))
        path.cells.push_back(static_cast<std::uint32_t>(c));
    }
    path.region_route = regions_along(map, path.cells);
    finish_path(map, overlay, shortcut_, request.start, request.goal,
                {points.begin(), points.end()}, path);
  }
}

}  // namespace hycar::deliberative
