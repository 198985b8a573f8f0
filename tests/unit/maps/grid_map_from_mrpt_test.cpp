#include <catch2/catch.hpp>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cmath>
#include <vector>

#include "hycar/core/input_error.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/grid_options.h"
#include "hycar/maps/polygon_map.h"

using hycar::maps::GridMap;
using mrpt::maps::COccupancyGridMap2D;
using mrpt::math::TPoint2D;
using mrpt::math::TPolygon2D;

namespace {

GridMap room_with_pillar(double robot_radius) {
  hycar::maps::PolygonWithHoles p;
  p.outer = TPolygon2D(std::vector<TPoint2D>{{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  p.holes.push_back(
      TPolygon2D(std::vector<TPoint2D>{{1.0, 0.4}, {1.0, 0.6}, {1.2, 0.6}, {1.2, 0.4}}));
  hycar::maps::GridOptions o;
  // Exact in float, as MRPT keeps it: the inflation threshold then matches to the bit.
  o.resolution = 1.0 / 32;
  o.robot_radius = robot_radius;
  return GridMap::rasterize(hycar::maps::PolygonMap({p}), o);
}

}  // namespace

TEST_CASE("GridMap::from_mrpt reads back what to_mrpt wrote", "[maps][grid]") {
  const GridMap g = room_with_pillar(0.05);
  const GridMap back = GridMap::from_mrpt(g.to_mrpt(), g.robot_radius());
  REQUIRE(back.width() == g.width());
  REQUIRE(back.height() == g.height());
  CHECK(back.resolution() == Approx(g.resolution()).epsilon(1e-6));
  CHECK(back.x_min() == Approx(g.x_min()).margin(1e-6));
  CHECK(back.y_min() == Approx(g.y_min()).margin(1e-6));
  CHECK(back.free_cells() == g.free_cells());
  // The configuration space is inflated again, with the same rule as rasterize.
  CHECK(back.cspace_free_cells() == g.cspace_free_cells());
}

TEST_CASE("GridMap::from_mrpt keeps only cells more likely free than not", "[maps][grid]") {
  COccupancyGridMap2D m(0, 1, 0, 1, 0.1f);
  REQUIRE(m.getSizeX() == 10);
  // A fresh MRPT grid is all unknown (0.5): nothing is free.
  CHECK(GridMap::from_mrpt(m).free_cell_count() == 0);
  m.setCell(2, 3, 0.9f);
  m.setCell(4, 3, 0.55f);
  m.setCell(6, 3, 0.2f);
  const GridMap g = GridMap::from_mrpt(m);
  CHECK(g.free_cell_count() == 2);
  CHECK(g.is_free(2, 3));
  CHECK(g.is_free(4, 3));
  CHECK_FALSE(g.is_free(6, 3));
  CHECK_FALSE(g.is_free(5, 5));
  // Without a robot radius the configuration space is the free space itself.
  CHECK(g.cspace_free_cells() == g.free_cells());
  // MRPT's cy grows with y, as GridMap's does.
  CHECK(g.cell_center(2, 3).y == Approx(0.35).margin(1e-6));
}

TEST_CASE("GridMap::from_mrpt rejects a bad robot radius", "[maps][grid]") {
  const COccupancyGridMap2D m(0, 1, 0, 1, 0.1f);
  CHECK_THROWS_AS(GridMap::from_mrpt(m, -0.1), hycar::InputError);
  CHECK_THROWS_AS(GridMap::from_mrpt(m, std::nan("")), hycar::InputError);
}
