#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hycar::deliberative {

class PlanningMap;
class RegionRouter;

// For every crossing point of the router, the configuration-space grid distance from each cell
// of the two regions its portal joins to the point's cell (8-connected, the search's integer
// costs, walls of the map only). Computed once per map and point, when a route first passes the
// point (ensure): one Dijkstra per point over two regions, one uint32 per cell and point of an
// adjacent portal. Computing every point's field up front took 77 s on the 282 x 121 m
// Hôtel-Dieu floor at 5 cm (726 portals, courtyards of 400 000 cells), for a plan that uses ten.
//
// It lets the hierarchical planner's guided search know how far a cell really is from the next
// crossing of its route when a wall end stands in between; a straight-line estimate is then off
// by the detour, and the search spreads over every cell closer than that detour.
class CrossingDistances {
 public:
  static constexpr std::uint32_t kUnreached = std::numeric_limits<std::uint32_t>::max();

  // `map` and `router` must outlive this (the planner holds all three).
  CrossingDistances(const PlanningMap& map, const RegionRouter& router);

  // Computes `point`'s field if no call has yet; distance, field and between read only the
  // fields so computed (a point not ensured reads as unreached everywhere).
  void ensure(int point);

  // In GridAstar units (kStraight per straight step); kUnreached outside the point's two
  // regions, where walls cut the cell off, or when the point's own cell is not passable.
  std::uint32_t distance(int point, std::uint32_t cell) const {
    const int r = region_of_[cell];
    const auto& f = fields_[static_cast<std::size_t>(point)];
    if (r == f.region[0])
      return f.side[0][rank_[cell]];
    if (r == f.region[1])
      return f.side[1][rank_[cell]];
    return kUnreached;
  }
  // The distances of `point`'s field over the cells of `region` (in PlanningMap::region_cells
  // order, see rank()), or null when the field does not cover that region: for a search that
  // looks up many cells of one region.
  const std::uint32_t* field(int point, int region) const {
    const auto& f = fields_[static_cast<std::size_t>(point)];
    for (int s = 0; s < 2; ++s) {
      if (f.region[s] == region)
        return f.side[s].data();
    }
    return nullptr;
  }
  // Each cell's position in its region's cell list.
  const std::uint32_t* rank() const { return rank_.data(); }

  // The grid distance between two crossing points through a region both their portals touch
  // (their cells may lie on the far side of their portals, just outside the other's field).
  std::uint32_t between(int a, int b) const;
  // Bytes the fields take, for the record.
  std::size_t bytes() const;

 private:
  struct Field {
    std::array<int, 2> region{-1, -1};
    std::array<std::vector<std::uint32_t>, 2> side;  // aligned with PlanningMap::region_cells
    // Crossing cells one step outside the two regions, reached from inside: (point, distance).
    std::vector<std::pair<int, std::uint32_t>> beyond;
  };

  const PlanningMap* map_;
  const RegionRouter* router_;
  std::vector<std::int32_t> region_of_;  // the topology's, kept beside rank_ for locality
  std::vector<std::uint32_t> rank_;      // position of each cell in its region's cell list
  std::vector<Field> fields_;
  std::vector<bool> computed_;             // by point: its field was computed
  std::vector<std::uint32_t> point_cell_;  // each point's cell, or kUnreached off the grid
  // The points whose cell each cell is, for recording the crossings just outside a field.
  std::unordered_map<std::uint32_t, std::vector<int>> points_at_;
};

}  // namespace hycar::deliberative
