#pragma once

// A drawing read through all three views (polygons, grid, topology) with the defaults a user
// without a config gets, but whole rooms as regions so that regions count rooms: for the
// tests of how walls and their gaps are read.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/polygon_map.h"
#include "hycar/maps/topo_map.h"
#include "support/region_graph.h"
#include "support/temp_dir.h"

namespace hycar::test {

struct PlanViews {
  using PolygonMap = maps::PolygonMap;
  using GridMap = maps::GridMap;
  using TopoMap = maps::TopoMap;

  PolygonMap polygons;
  GridMap grid;
  TopoMap topo;

  explicit PlanViews(const std::filesystem::path& dxf, const maps::DxfOptions& o = {}) {
    polygons = PolygonMap::from_drawing(maps::read_dxf(dxf, o), o);
    maps::GridOptions g;
    g.resolution = 0.05;
    g.robot_radius = 0.1;
    grid = GridMap::rasterize(polygons, g);
    maps::TopoOptions t;
    t.decomposition = maps::Decomposition::Rooms;
    topo = TopoMap::build(polygons, grid, t);
  }

  std::size_t gap_doors() const {
    std::size_t n = 0;
    for (const maps::Door& d : polygons.doors())
      n += d.from_wall_gap;
    return n;
  }

  // Every region reached from region 0 through traversable door portals.
  bool connected_through_doors() const {
    return all_reached(topo, [](const maps::RegionEdge& e) {
      return std::any_of(e.portals.begin(), e.portals.end(),
                         [](const maps::Portal& p) { return p.door && p.traversable; });
    });
  }

  maps::WallStyle style_of(const std::string& layer) const {
    for (const auto& s : polygons.wall_styles()) {
      if (s.layer == layer)
        return s.style;
    }
    FAIL("no wall style for layer " << layer);
    return maps::WallStyle::Auto;
  }
};

// The plan `write` draws into a file, through all three views.
template <class Write>
PlanViews drawn(Write&& write) {
  TempDir dir;
  write(dir.file("plan.dxf"));
  return PlanViews(dir.file("plan.dxf"));
}

}  // namespace hycar::test
