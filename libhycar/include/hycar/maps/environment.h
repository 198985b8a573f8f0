#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/maps_config.h"
#include "hycar/maps/polygon_map.h"
#include "hycar/maps/topo_map.h"

namespace hycar {
class Progress;
}

namespace hycar::maps {

// The three views of one environment (paper §2.1.1), built once from a blueprint: polygon map,
// grid, and (when asked) the topological map.
struct Environment {
  struct Timings {
    double read_s = 0, polygons_s = 0, grid_s = 0, topology_s = 0;
    double total() const { return read_s + polygons_s + grid_s + topology_s; }
  };

  DxfDrawing drawing;
  PolygonMap polygons;
  GridMap grid;
  std::optional<TopoMap> topology;
  Timings timings;

  // `on_failure` is called with what was built before a later stage failed on bad input (the
  // drawing read: its units, layer roles, walls and doors), just before the error propagates,
  // so that `--explain` can still tell a user what was inferred from the plan that failed.
  static Environment build(const std::filesystem::path& dxf, const MapsConfig& config,
                           bool with_topology, Progress* progress = nullptr,
                           const std::function<void(const Environment&)>& on_failure = {});

  // "extent 2.58 x 2.58 m, 66564 cells (51234 free), 9 regions, 10 edges, 11 portals"
  std::string summary() const;
};

}  // namespace hycar::maps
