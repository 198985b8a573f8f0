#pragma once

#include <mrpt/math/TPoint2D.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "hycar/deliberative/obstacle_overlay.h"
#include "hycar/deliberative/path.h"
#include "hycar/deliberative/planner_options.h"

namespace hycar::deliberative {

class PlanningMap;

struct PlanRequest {
  mrpt::math::TPoint2D start;
  mrpt::math::TPoint2D goal;
  // The map updater's obstacles at the time of the request; null plans on the map alone.
  std::shared_ptr<const ObstacleOverlay> overlay;
};

// The deliberative layer's replaceable part, in the manner of nav2_core::GlobalPlanner: one call
// from a start to a goal. A planner keeps its search workspace between calls, so one instance
// serves one thread. Start and goal are expected to be checked already (goal_check.h); one that
// is not passable gives a Path with found = false and the reason.
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual PlannerType type() const = 0;
  virtual Path plan(const PlanRequest& request) = 0;
  // The cells the last plan's final search expanded, for pictures; empty when the planner
  // cannot say.
  virtual std::vector<std::uint32_t> last_expanded() const { return {}; }

  // The planner [planner] type names, on the shared map.
  static std::unique_ptr<GlobalPlanner> create(const PlannerOptions& options,
                                               std::shared_ptr<const PlanningMap> map);
};

}  // namespace hycar::deliberative
