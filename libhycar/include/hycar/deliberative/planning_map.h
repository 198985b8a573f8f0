#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TSegment2D.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "hycar/deliberative/obstacle_overlay.h"
#include "hycar/maps/environment.h"

namespace hycar::deliberative {

// One portal of the topology, flattened out of its edge so that planners can index portals
// directly.
struct PortalRef {
  int edge = 0;   // index into TopoMap::edges()
  int index = 0;  // index into that edge's portals
  int region_a = 0, region_b = 0;
  mrpt::math::TSegment2D segment;
  bool traversable = true;  // the topology's width test
  // Cells along the segment: the portal is open while one of them is passable.
  std::vector<std::uint32_t> cells;
};

// What every planner reads of the environment, built once per map and read-only after that:
// the grid and its configuration space, the topology, each region's cells, the portals, and the
// distance from every cell to the nearest wall. Planners share it through shared_ptr<const>.
class PlanningMap {
 public:
  // The environment must carry its topology; throws std::invalid_argument otherwise.
  explicit PlanningMap(std::shared_ptr<const maps::Environment> env);

  const maps::Environment& environment() const { return *env_; }
  const maps::GridMap& grid() const { return env_->grid; }
  const maps::TopoMap& topology() const { return *env_->topology; }

  // Free in configuration space and not blocked by the overlay (which may be null).
  bool passable(std::size_t cell, const ObstacleOverlay* overlay) const {
    return cspace_[cell] != 0 && !(overlay && overlay->blocks(cell));
  }
  // Distance from the cell's centre to the nearest wall (occupied cell boundary), m.
  float wall_distance(std::size_t cell) const { return wall_distance_[cell]; }
  int region_of_cell(std::size_t cell) const { return topology().region_of_cell(cell); }
  const std::vector<std::uint32_t>& region_cells(int region) const {
    return region_cells_[static_cast<std::size_t>(region)];
  }
  const std::vector<PortalRef>& portals() const { return portals_; }
  // Portal ids touching a region.
  const std::vector<int>& region_portals(int region) const {
    return region_portals_[static_cast<std::size_t>(region)];
  }
  // A portal is open when the topology calls it traversable and one of its cells is passable.
  bool portal_open(int portal, const ObstacleOverlay* overlay) const;

  // The cell holding a world point, or -1 outside the grid.
  std::int64_t cell_at(const mrpt::math::TPoint2D& p) const;
  mrpt::math::TPoint2D cell_centre(std::uint32_t cell) const;

 private:
  std::shared_ptr<const maps::Environment> env_;
  const std::uint8_t* cspace_ = nullptr;  // env_->grid's layer, alive as long as env_
  std::vector<float> wall_distance_;
  std::vector<std::vector<std::uint32_t>> region_cells_;
  std::vector<PortalRef> portals_;
  std::vector<std::vector<int>> region_portals_;
};

}  // namespace hycar::deliberative
