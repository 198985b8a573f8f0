#include "hycar/localizer/ray_cast_oracle.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "hycar/core/input_error.h"
#include "hycar/localizer/expected_range_table.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/grid_options.h"
#include "hycar/maps/polygon_map.h"
#include "support/exact_ray_caster.h"

using hycar::localizer::ExpectedRangeTable;
using hycar::localizer::RayCastOracle;
using hycar::maps::GridMap;
using mrpt::math::TPoint2D;
using mrpt::math::TPolygon2D;

namespace {

// Walls on cell boundaries, so that the grid is the exact map and any error is the oracle's.
hycar::maps::PolygonMap room_polygons() {
  hycar::maps::PolygonWithHoles p;
  p.outer = TPolygon2D(std::vector<TPoint2D>{{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  p.holes.push_back(
      TPolygon2D(std::vector<TPoint2D>{{2.0, 0.8}, {2.0, 1.2}, {2.4, 1.2}, {2.4, 0.8}}));
  return hycar::maps::PolygonMap({p});
}

GridMap rasterized_room() {
  hycar::maps::GridOptions o;
  o.resolution = 0.05;
  o.robot_radius = 0;
  o.margin = 0.1;
  return GridMap::rasterize(room_polygons(), o);
}

}  // namespace

TEST_CASE("RayCastOracle agrees with closed-form ray-polygon intersection",
          "[localizer][ray_cast]") {
  // An independent answer: the walls' edges intersected in closed form, no grid. Where the walls
  // lie on cell boundaries the two must agree up to the ray caster's sub-cell precision.
  const GridMap g = rasterized_room();
  const RayCastOracle oracle(g, 10);
  const hycar::test::ExactRayCaster exact(room_polygons());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.05, 3.95), uy(0.05, 1.95),
      uh(-std::numbers::pi, std::numbers::pi);
  int compared = 0;
  double worst = 0;
  while (compared < 2000) {
    const double x = ux(rng), y = uy(rng), h = uh(rng);
    const int cx = g.cell_x(x), cy = g.cell_y(y);
    if (!g.inside(cx, cy) || !g.is_free(cx, cy))
      continue;  // the hole
    worst = std::max(worst, std::abs(oracle.expected(x, y, h) - exact.range(x, y, h, 10)));
    ++compared;
  }
  INFO("largest difference " << worst << " m");
  CHECK(worst < 1e-6);
}

TEST_CASE("RayCastOracle measures to the first occupied cell", "[localizer][ray_cast]") {
  const GridMap g = rasterized_room();
  const RayCastOracle oracle(g, 10);
  // From (0.5, 0.5): the east wall at x = 4, the west wall at x = 0, the floor at y = 0.
  CHECK(oracle.expected(0.5, 0.5, 0) == Approx(3.5).margin(1e-6));
  CHECK(oracle.expected(0.5, 0.5, std::numbers::pi) == Approx(0.5).margin(1e-6));
  CHECK(oracle.expected(0.5, 0.5, -std::numbers::pi / 2) == Approx(0.5).margin(1e-6));
  // The pillar's west face at x = 2 stops a beam at y = 1.
  CHECK(oracle.expected(0.5, 1.0, 0) == Approx(1.5).margin(1e-6));
  // 45 degrees into the corner (4, 2) from (3, 1): exactly sqrt(2).
  CHECK(oracle.expected(3.0, 1.0, std::numbers::pi / 4) ==
        Approx(std::numbers::sqrt2).margin(1e-6));
}

TEST_CASE("RayCastOracle caps at max range and answers 0 off free space", "[localizer][ray_cast]") {
  const GridMap g = rasterized_room();
  const RayCastOracle oracle(g, 1.0);
  CHECK(oracle.expected(0.5, 0.5, 0) == 1.0);
  CHECK(oracle.expected(2.2, 1.0, 0) == 0);  // inside the pillar
  CHECK(oracle.expected(-5, 0.5, 0) == 0);   // off the grid
  CHECK(oracle.expected(0.5, std::numeric_limits<double>::quiet_NaN(), 0) == 0);
  CHECK(oracle.expected(0.5, 0.5, std::numeric_limits<double>::infinity()) == 0);
  CHECK_THROWS_AS(RayCastOracle(g, 0), hycar::InputError);
}

TEST_CASE("RayCastOracle agrees with the expected-range table on its rays",
          "[localizer][ray_cast]") {
  // The table casts from cell centres along its headings: at those points and headings the two
  // must give the same ranges, up to the table's 16-bit quantisation.
  const GridMap g = rasterized_room();
  constexpr int kHeadings = 36;
  constexpr double kRange = 5;
  const auto table = ExpectedRangeTable::build(g, 0, kRange, kHeadings, 1 << 26);
  const RayCastOracle oracle(g, kRange);
  std::mt19937 rng(7);
  int compared = 0;
  for (int n = 0; n < 2000; ++n) {
    const int cx = static_cast<int>(rng() % static_cast<unsigned>(g.width()));
    const int cy = static_cast<int>(rng() % static_cast<unsigned>(g.height()));
    if (!g.is_free(cx, cy))
      continue;
    const auto c = g.cell_center(cx, cy);
    const double heading = static_cast<int>(rng() % kHeadings) * 2 * std::numbers::pi / kHeadings;
    REQUIRE(oracle.expected(c.x, c.y, heading) ==
            Approx(table->expected(c.x, c.y, heading)).margin(kRange / 65535 + 1e-9));
    ++compared;
  }
  CHECK(compared > 500);
}
