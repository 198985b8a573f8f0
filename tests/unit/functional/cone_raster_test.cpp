#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <utility>

#include "hycar/functional/cone_raster.h"

using hycar::functional::ConeRing;
using hycar::functional::for_each_cell;

namespace {

// How far a cell centre lies inside the ring (negative outside): the smallest margin over its
// four boundaries, in cells or (for the edges) cells of perpendicular distance.
double inside_margin(const ConeRing& r, int cx, int cy) {
  const double dx = cx + 0.5 - r.x, dy = cy + 0.5 - r.y;
  const double d = std::hypot(dx, dy);
  const double e1x = std::cos(r.heading - r.half_aperture),
               e1y = std::sin(r.heading - r.half_aperture);
  const double e2x = std::cos(r.heading + r.half_aperture),
               e2y = std::sin(r.heading + r.half_aperture);
  return std::min({d - r.inner, r.outer - d, e1x * dy - e1y * dx, dx * e2y - dy * e2x});
}

}  // namespace

TEST_CASE("cone raster: visits exactly the cells whose centre lies in the ring, once each",
          "[functional]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-10, 70), angle(-4, 4), half(0, 1.5), radius(0, 40);
  constexpr int kWidth = 60, kHeight = 50;
  int visited_total = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double a = radius(rng), b = radius(rng);
    const ConeRing ring{pos(rng), pos(rng), angle(rng), half(rng), std::min(a, b), std::max(a, b)};
    std::set<std::pair<int, int>> seen;
    int calls = 0;
    for_each_cell(ring, kWidth, kHeight, [&](int cx, int cy) {
      ++calls;
      seen.insert({cx, cy});
      CHECK(cx >= 0);
      CHECK(cy >= 0);
      CHECK(cx < kWidth);
      CHECK(cy < kHeight);
    });
    CHECK(calls == static_cast<int>(seen.size()));
    visited_total += calls;
    for (int cy = 0; cy < kHeight; ++cy) {
      for (int cx = 0; cx < kWidth; ++cx) {
        const double m = inside_margin(ring, cx, cy);
        // Cells on a boundary to rounding may go either way.
        if (std::abs(m) < 1e-9)
          continue;
        INFO("trial " << trial << " cell " << cx << "," << cy << " margin " << m);
        CHECK((m > 0) == seen.contains({cx, cy}));
      }
    }
  }
  // The random rings are not all empty or all off the grid.
  CHECK(visited_total > 10000);
}

TEST_CASE("cone raster: a cone straight up or down reaches the top or bottom of its circle",
          "[functional]") {
  for (const double heading : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
    int farthest = 0;
    for_each_cell(ConeRing{20.5, 20.5, heading, 0.3, 0, 10.2}, 41, 41,
                  [&](int, int cy) { farthest = std::max(farthest, std::abs(cy - 20)); });
    CHECK(farthest == 10);
  }
}
