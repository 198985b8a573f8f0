#include "hycar/deliberative/global_planner.h"

#include "hycar/deliberative/astar_planner.h"
#include "hycar/deliberative/hierarchical_planner.h"
#include "hycar/deliberative/mrpt_planner.h"

namespace hycar::deliberative {

std::unique_ptr<GlobalPlanner> GlobalPlanner::create(const PlannerOptions& options,
                                                     std::shared_ptr<const PlanningMap> map) {
  switch (options.planner_type()) {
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
