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
// serves one thread. Start and goal are expected to be checked already (place.h); one that is
// not passable gives a Path with found = false and the reason.
//
// plan() does what every planner shares (the endpoint check, the total time, the reason for a
// failure); the implementations supply only search().
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual PlannerType type() const = 0;
  Path plan(const PlanRequest& request);
  // The cells the last plan's final search expanded, for pictures; empty when the planner
  // cannot say.
  virtual std::vector<std::uint32_t> last_expanded() const { return {}; }

  // The planner [planner] type names, on the shared map.
  static std::unique_ptr<GlobalPlanner> create(const PlannerOptions& options,
                                               std::shared_ptr<const PlanningMap> map);

 protected:
  GlobalPlanner(std::shared_ptr<const PlanningMap> map, bool shortcut)
      : map_(std::move(map)), shortcut_(shortcut) {}

  // The cells of a request's start and goal, both passable.
  struct Endpoints {
    std::uint32_t start = 0;
    std::uint32_t goal = 0;
  };
  // The search proper: fills the path (found, cells, route, expansions, phase times).
  virtual void search(const PlanRequest& request, const Endpoints& ends, Path& path) = 0;
  // A found cell path becomes the path's cells and, through finish_path, its waypoints.
  void adopt_cells(const PlanRequest& request, std::vector<std::uint32_t> cells, Path& path) const;

  std::shared_ptr<const PlanningMap> map_;
  bool shortcut_;
};

}  // namespace hycar::deliberative
