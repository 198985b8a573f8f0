// Speed of the environment-map layer. Target (issue 2): office.dxf, DXF -> grid -> topology at
// 5 cm, under 2 s in total on the 2-core reference machine.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "hycar/core/input_error.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/polygon_map.h"

using namespace hycar::maps;

namespace {

std::filesystem::path shipped(const char* name) {
  return std::filesystem::path(HYCAR_SOURCE_DIR) / "maps" / name;
}

void report_stages(const char* what, const Environment& env) {
  const auto& t = env.timings;
  std::printf(
      "%s: read %.3f s, polygons %.3f s, grid %.3f s, topology %.3f s, total %.3f s\n  %s\n", what,
      t.read_s, t.polygons_s, t.grid_s, t.topology_s, t.total(), env.summary().c_str());
}

MapsConfig office_config(double resolution) {
  MapsConfig config;
  config.grid.resolution = resolution;
  config.grid.robot_radius = 0.25;
  config.topology.min_region_area = 2.0;
  return config;
}

}  // namespace

TEST_CASE("office.dxf to grid and topology at 5 cm", "[bench][maps]") {
  const MapsConfig config = office_config(0.05);
  report_stages("office 5 cm", Environment::build(shipped("office.dxf"), config, true));
  BENCHMARK("office.dxf -> grid -> topology, 5 cm") {
    return Environment::build(shipped("office.dxf"), config, true).topology->regions().size();
  };
}

TEST_CASE("trinity.dxf to grid and topology at 1 cm", "[bench][maps]") {
  const MapsConfig config;
  report_stages("trinity 1 cm", Environment::build(shipped("trinity.dxf"), config, true));
  BENCHMARK("trinity.dxf -> grid -> topology, 1 cm") {
    return Environment::build(shipped("trinity.dxf"), config, true).topology->regions().size();
  };
}

TEST_CASE("office.dxf to grid and topology at 1 cm", "[bench][maps]") {
  const MapsConfig config = office_config(0.01);
  report_stages("office 1 cm", Environment::build(shipped("office.dxf"), config, true));
  BENCHMARK("office.dxf -> grid -> topology, 1 cm") {
    return Environment::build(shipped("office.dxf"), config, true).topology->regions().size();
  };
}

// The size check comes before any allocation: refusing a grid of 10^12 cells costs what
// computing its size does (issue 14 moved this from a timing in grid_map_test).
TEST_CASE("a grid over max_memory_mib is refused before allocating", "[bench][maps]") {
  const PolygonMap huge({{mrpt::math::TPolygon2D(std::vector<mrpt::math::TPoint2D>{
                              {0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}),
                          {}}});
  GridOptions o;
  o.resolution = 0.001;
  o.max_memory_mib = 64;
  BENCHMARK("refusing a 1000100 x 1000100 grid") {
    try {
      (void)GridMap::rasterize(huge, o);
      return false;
    } catch (const hycar::InputError&) {
      return true;
    }
  };
}
