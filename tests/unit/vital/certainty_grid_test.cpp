#include <catch2/catch.hpp>

#include <vector>

#include "hycar/vital/certainty_grid.h"

using hycar::vital::CertaintyGrid;
using mrpt::math::TPoint2D;

namespace {

// The certainty of every cell within `radius` of `around`, in visiting order.
std::vector<double> certainties(const CertaintyGrid& g, const TPoint2D& around, double radius) {
  std::vector<double> out;
  g.for_each_within(around, radius, [&](const TPoint2D&, double c) { out.push_back(c); });
  return out;
}

}  // namespace

TEST_CASE("certainty grid: echoes raise a cell up to the cap, passes lower it", "[vital]") {
  CertaintyGrid g(
      {.cell_size = 0.02, .cells = 16, .increment = 3, .decrement = 1, .max_certainty = 15});
  g.centre_on({0, 0});
  CHECK(certainties(g, {0, 0}, 1).empty());
  g.add_echo({0.05, 0.01});
  REQUIRE(certainties(g, {0, 0}, 1) == std::vector<double>{0.2});
  for (int i = 0; i < 10; ++i)
    g.add_echo({0.05, 0.01});
  CHECK(certainties(g, {0, 0}, 1) == std::vector<double>{1.0});
  // A reading along the x axis past the cell lowers it; one that ends in it leaves it alone.
  g.clear_ray({0, 0.01}, 0, 0.05);
  CHECK(certainties(g, {0, 0}, 1) == std::vector<double>{1.0});
  g.clear_ray({0, 0.01}, 0, 0.1);
  CHECK(certainties(g, {0, 0}, 1) == std::vector<double>{14.0 / 15});
  g.age();
  CHECK(certainties(g, {0, 0}, 1) == std::vector<double>{13.0 / 15});
  CHECK(certainties(g, {0.3, 0}, 0.1).empty());  // out of the radius asked for
}

TEST_CASE("certainty grid: cells fall out of the window as it scrolls", "[vital]") {
  CertaintyGrid g(
      {.cell_size = 0.02, .cells = 16, .increment = 3, .decrement = 1, .max_certainty = 15});
  g.centre_on({0, 0});
  g.add_echo({0.05, 0});
  // 16 cells of 2 cm keep 14 cm either side of the centre: 20 cm on, the echo is out of reach.
  g.centre_on({0.25, 0});
  CHECK(certainties(g, {0.05, 0}, 0.01).empty());
  g.add_echo({0.37, 0});  // 16 cells on from the old echo: same slot, taken over
  g.centre_on({0, 0});
  CHECK(certainties(g, {0, 0}, 1).empty());
  // An echo beyond reach is not entered.
  g.add_echo({0.5, 0});
  CHECK(certainties(g, {0, 0}, 1).empty());
}
