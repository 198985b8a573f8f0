#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/nav/planners/PlannerSimple2D.h>

#include <cstdint>
#include <memory>

#include "hycar/deliberative/global_planner.h"

namespace hycar::deliberative {

// MRPT's PlannerSimple2D (a wavefront over the whole grid) on the very grid the other planners
// search: the configuration space with the overlay's blocked cells marked occupied, and no
// further growing of obstacles. It is the reference the benchmarks time ours against.
class MrptPlanner final : public GlobalPlanner {
 public:
  MrptPlanner(const PlannerOptions& options, std::shared_ptr<const PlanningMap> map);
  PlannerType type() const override { return PlannerType::Mrpt; }

 private:
  void search(const PlanRequest& request, const Endpoints& ends, Path& path) override;
  // Rebuilds the MRPT grid when the overlay changed; the conversion is timed as reduced_grid.
  double sync_grid(const std::shared_ptr<const ObstacleOverlay>& overlay);

  mrpt::nav::PlannerSimple2D planner_;
  mrpt::maps::COccupancyGridMap2D grid_;
  std::shared_ptr<const ObstacleOverlay> grid_overlay_;  // held, so that its address stays its own
  std::uint64_t grid_version_ = 0;
  bool grid_ready_ = false;
};

}  // namespace hycar::deliberative
