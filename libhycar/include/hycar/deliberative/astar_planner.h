#pragma once

#include <memory>

#include "hycar/deliberative/global_planner.h"
#include "hycar/deliberative/grid_astar.h"

namespace hycar::deliberative {

// The baseline of the paper's planning experiment: A* over every passable cell of the grid.
class AstarPlanner final : public GlobalPlanner {
 public:
  AstarPlanner(const PlannerOptions& options, std::shared_ptr<const PlanningMap> map);
  PlannerType type() const override { return PlannerType::Astar; }
  std::vector<std::uint32_t> last_expanded() const override { return astar_.expanded(); }

 private:
  void search(const PlanRequest& request, const Endpoints& ends, Path& path) override;

  GridAstar astar_;
};

}  // namespace hycar::deliberative
