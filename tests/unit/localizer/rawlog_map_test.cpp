#include "hycar/localizer/rawlog_map.h"

#include <catch2/catch.hpp>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <fstream>
#include <string>

#include "hycar/core/input_error.h"
#include "localizer/rawlog_synthetic.h"
#include "support/blueprints.h"
#include "support/temp_dir.h"

using Catch::Matchers::Contains;
using hycar::InputError;
using hycar::localizer::load_rawlog_map;
using hycar::localizer::RawlogOptions;
using hycar::maps::MapsConfig;
using hycar::test::TempDir;

namespace {

MapsConfig maps_config(double resolution, double robot_radius) {
  MapsConfig c;
  c.grid.resolution = resolution;
  c.grid.robot_radius = robot_radius;
  return c;
}

std::string rawlog_map_error(const std::filesystem::path& file) {
  try {
    load_rawlog_map(file, MapsConfig{}, RawlogOptions{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("load_rawlog_map reads an MRPT grid at its own geometry", "[localizer][rawlog]") {
  TempDir dir;
  const auto world = hycar::test::synthetic_room();
  hycar::test::write_gridmap(dir.file("room.gridmap.gz"), world);
  // [grid] resolution does not apply to a grid that has its own; the robot radius does.
  const auto map = load_rawlog_map(dir.file("room.gridmap.gz"), maps_config(0.2, 0.1), {});
  CHECK(map.format == "gridmap");
  CHECK(map.grid.width() == world.width());
  CHECK(map.grid.resolution() == Approx(world.resolution()));
  CHECK(map.grid.free_cells() == world.free_cells());
  CHECK(map.grid.cspace_free_cells() == world.cspace_free_cells());
}

TEST_CASE("load_rawlog_map builds a grid from a simple map's scans", "[localizer][rawlog]") {
  TempDir dir;
  const auto world = hycar::test::synthetic_room();
  hycar::test::write_simplemap(dir.file("room.simplemap.gz"),
                               hycar::test::synthetic_room_polygons(),
                               hycar::test::synthetic_path());
  const auto map = load_rawlog_map(dir.file("room.simplemap.gz"), maps_config(0.05, 0), {});
  CHECK(map.format == "simplemap");
  CHECK(map.grid.resolution() == Approx(0.05));
  // The scans saw most of the room, and what they saw as free is free in the room.
  std::size_t seen = 0, wrong = 0;
  for (int cy = 0; cy < map.grid.height(); ++cy) {
    for (int cx = 0; cx < map.grid.width(); ++cx) {
      if (!map.grid.is_free(cx, cy))
        continue;
      ++seen;
      const auto c = map.grid.cell_center(cx, cy);
      const int wx = world.cell_x(c.x), wy = world.cell_y(c.y);
      wrong += world.inside(wx, wy) && world.is_free(wx, wy) ? 0 : 1;
    }
  }
  CHECK(seen > world.free_cell_count() / 2);
  CHECK(wrong < seen / 50);
}

TEST_CASE("load_rawlog_map rasterises a DXF blueprint", "[localizer][rawlog]") {
  TempDir dir;
  hycar::test::write_two_rooms(dir.file("rooms.dxf"), {});
  const auto map = load_rawlog_map(dir.file("rooms.dxf"), maps_config(0.05, 0), {});
  CHECK(map.format == "dxf");
  const double area = static_cast<double>(map.grid.free_cell_count()) * 0.05 * 0.05;
  CHECK(area == Approx(hycar::test::kTwoRoomsFreeArea).epsilon(0.02));
}

TEST_CASE("load_rawlog_map names the file of a bad map", "[localizer][rawlog]") {
  TempDir dir;
  CHECK_THAT(rawlog_map_error(dir.file("map.png")), Contains("map.png: unknown map format"));
  CHECK_THAT(rawlog_map_error(dir.file("map.tar.gz")), Contains("unknown map format"));
  CHECK_THAT(rawlog_map_error(dir.file("none.gridmap.gz")),
             Contains("none.gridmap.gz: no such file"));
  std::ofstream(dir.file("junk.simplemap")) << "junk";
  CHECK_THAT(rawlog_map_error(dir.file("junk.simplemap")),
             Contains("junk.simplemap: not an MRPT simple map"));
  // A file of the other kind.
  hycar::test::write_gridmap(dir.file("grid.simplemap.gz"), hycar::test::synthetic_room());
  CHECK_THAT(rawlog_map_error(dir.file("grid.simplemap.gz")), Contains("not an MRPT simple map"));
}

TEST_CASE("load_rawlog_map refuses a grid needing more than [grid] max_memory_mib",
          "[localizer][rawlog][bounded]") {
  TempDir dir;
  // 2000 x 2000 cells: 8 MB in MRPT, more in HyCAR's grid.
  mrpt::maps::COccupancyGridMap2D large(-50, 50, -50, 50, 0.05f);
  large.fill(1.0f);  // all free
  {
    mrpt::io::CFileGZOutputStream stream(dir.file("large.gridmap.gz").string());
    mrpt::serialization::archiveFrom(stream) << large;
  }
  MapsConfig capped = maps_config(0.05, 0);
  capped.grid.max_memory_mib = 4;
  try {
    load_rawlog_map(dir.file("large.gridmap.gz"), capped, {});
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains(dir.file("large.gridmap.gz").string()) &&
                             Contains("memory cap of 4 MiB set by [grid] max_memory_mib"));
  }
  // Under the default cap it is read, every cell of it.
  const auto map = load_rawlog_map(dir.file("large.gridmap.gz"), maps_config(0.05, 0), {});
  CHECK(map.grid.width() == 2000);
  CHECK(map.grid.height() == 2000);
}
