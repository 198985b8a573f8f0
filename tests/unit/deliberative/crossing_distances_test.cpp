#include <catch2/catch.hpp>

#include <memory>
#include <random>

#include "hycar/config/config_file.h"
#include "hycar/deliberative/crossing_distances.h"
#include "hycar/deliberative/grid_astar.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/deliberative/region_router.h"
#include "hycar/maps/environment.h"

using namespace hycar;

TEST_CASE("crossing distances: each field is the grid distance within its portal's two regions",
          "[deliberative]") {
  const auto env = std::make_shared<const maps::Environment>(maps::Environment::build(
      std::filesystem::path(HYCAR_SOURCE_DIR) / "maps/trinity.dxf", maps::MapsConfig{}, true));
  const deliberative::PlanningMap map(env);
  const deliberative::RegionRouter router(map, deliberative::RouteCost::Portals, 0.1);
  deliberative::CrossingDistances distances(map, router);
  deliberative::GridAstar astar(map.grid().width(), map.grid().height());
  std::mt19937 rng(4);
  int compared = 0, unreached = 0;
  for (std::size_t k = 0; k < router.points().size(); k += 3) {
    const int point = static_cast<int>(k);
    distances.ensure(point);
    const auto& portal = map.portals()[static_cast<std::size_t>(router.portal_of_point(point))];
    const std::int64_t source = map.cell_at(router.points()[k]);
    REQUIRE(source >= 0);
    const auto from = static_cast<std::uint32_t>(source);
    if (!map.passable(from, nullptr))
      continue;
    const auto inside = [&](std::uint32_t c) {
      const int r = map.region_of_cell(c);
      return map.passable(c, nullptr) && (r == portal.region_a || r == portal.region_b);
    };
    for (int side = 0; side < 2; ++side) {
      const auto& cells = map.region_cells(side == 0 ? portal.region_a : portal.region_b);
      std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
      for (int i = 0; i < 10; ++i) {
        const std::uint32_t to = cells[pick(rng)];
        const std::uint32_t d = distances.distance(point, to);
        const auto path = astar.search(from, to, inside);
        if (!path.found) {
          CHECK(d == deliberative::CrossingDistances::kUnreached);
          ++unreached;
          continue;
        }
        CHECK(static_cast<double>(d) ==
              Approx(path.cost * deliberative::GridAstar::kStraight).margin(0.5));
        ++compared;
      }
    }
    // A cell of neither region is outside the field.
    for (std::uint32_t c = 0; c < map.grid().cell_count(); c += 997) {
      const int r = map.region_of_cell(c);
      if (r != portal.region_a && r != portal.region_b)
        CHECK(distances.distance(point, c) == deliberative::CrossingDistances::kUnreached);
    }
  }
  CHECK(compared > 100);
  INFO("unreached " << unreached);
}
