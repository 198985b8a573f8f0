#include "hycar/localizer/expected_range_table.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "hycar/core/input_error.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/grid_options.h"
#include "hycar/maps/polygon_map.h"

using hycar::InputError;
using hycar::localizer::ExpectedRangeTable;
using hycar::maps::GridMap;
using hycar::maps::GridOptions;
using hycar::maps::PolygonMap;
using hycar::maps::PolygonWithHoles;
using mrpt::math::TPoint2D;
using mrpt::math::TPolygon2D;
using mrpt::math::TSegment2D;

namespace {

constexpr double kRes = 0.01;
constexpr double kAperture = std::numbers::pi / 6;
constexpr double kRange = 1.5;
constexpr int kHeadings = 72;
constexpr std::size_t kNoCap = std::numeric_limits<std::size_t>::max();

// Walls on cell boundaries, so that the grid is the exact map and any error is the table's.
PolygonMap aligned_room(bool pillar) {
  PolygonWithHoles p;
  p.outer = TPolygon2D(std::vector<TPoint2D>{{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  if (pillar) {
    p.holes.push_back(
        TPolygon2D(std::vector<TPoint2D>{{1.0, 0.6}, {1.0, 0.62}, {1.02, 0.62}, {1.02, 0.6}}));
  }
  return PolygonMap({p});
}

GridMap grid_of(const PolygonMap& map) {
  GridOptions o;
  o.resolution = kRes;
  o.robot_radius = 0;
  return GridMap::rasterize(map, o);
}

double cross(double ax, double ay, double bx, double by) {
  return ax * by - ay * bx;
}

// Nearest point of the map's edges inside the cone from o, by exact geometry: each edge is
// clipped to the cone's two half-planes (or intersected with the beam) and its nearest point
// taken.
double reference_range(const PolygonMap& map, TPoint2D o, double heading, double aperture,
                       double max_range) {
  double best = max_range;
  const double hx = std::cos(heading);
  const double hy = std::sin(heading);
  for (const TSegment2D& seg : map.boundary_segments()) {
    const double ax = seg.point1.x - o.x;
    const double ay = seg.point1.y - o.y;
    const double vx = seg.point2.x - seg.point1.x;
    const double vy = seg.point2.y - seg.point1.y;
    if (aperture == 0) {
      const double den = cross(hx, hy, vx, vy);
      if (den == 0)
        continue;
      const double t = cross(ax, ay, vx, vy) / den;
      const double s = cross(ax, ay, hx, hy) / den;
      if (t >= 0 && s >= 0 && s <= 1)
        best = std::min(best, t);
      continue;
    }
    double lo = 0;
    double hi = 1;
    // cross(e1, p(s)) >= 0 and cross(p(s), e2) >= 0, each linear in s.
    const double e1x = std::cos(heading - aperture / 2);
    const double e1y = std::sin(heading - aperture / 2);
    const double e2x = std::cos(heading + aperture / 2);
    const double e2y = std::sin(heading + aperture / 2);
    const double c[2][2] = {{cross(e1x, e1y, ax, ay), cross(e1x, e1y, vx, vy)},
                            {cross(ax, ay, e2x, e2y), cross(vx, vy, e2x, e2y)}};
    bool empty = false;
    for (const auto& [c0, c1] : c) {
      if (c1 == 0) {
        empty = empty || c0 < 0;
      } else if (c1 > 0) {
        lo = std::max(lo, -c0 / c1);
      } else {
        hi = std::min(hi, -c0 / c1);
      }
    }
    if (empty || lo > hi)
      continue;
    const double len2 = vx * vx + vy * vy;
    const double foot = std::clamp(-(ax * vx + ay * vy) / len2, lo, hi);
    best = std::min(best, std::hypot(ax + foot * vx, ay + foot * vy));
  }
  return best;
}

double quantum(double max_range) {
  return max_range / 65535.0;
}

TPoint2D random_free_centre(const GridMap& g, std::mt19937& rng) {
  std::uniform_int_distribution<int> x(0, g.width() - 1);
  std::uniform_int_distribution<int> y(0, g.height() - 1);
  for (;;) {
    const int cx = x(rng);
    const int cy = y(rng);
    if (g.is_free(cx, cy))
      return g.cell_center(cx, cy);
  }
}

double heading_of(int k) {
  return k * 2 * std::numbers::pi / kHeadings;
}

}  // namespace

TEST_CASE("A beam from the room centre facing east reads the distance to the east wall",
          "[localizer]") {
  const GridMap g = grid_of(aligned_room(false));
  const auto table = ExpectedRangeTable::build(g, 0.0, 3.0, kHeadings, kNoCap);
  CHECK(table->stride() == 1);
  CHECK(table->expected(1.0, 0.5, 0.0) == Approx(1.0).margin(kRes + quantum(3.0)));
  // Facing west from the same cell, and a heading just off a stored one rounds to it.
  CHECK(table->expected(1.0, 0.5, std::numbers::pi + 0.01) ==
        Approx(1.0).margin(kRes + quantum(3.0)));
  // The north wall, 0.5 m away.
  CHECK(table->expected(1.0, 0.5, std::numbers::pi / 2) == Approx(0.5).margin(kRes + quantum(3.0)));
  // A wall beyond the range reads the range.
  const auto short_beam = ExpectedRangeTable::build(g, 0.0, 0.5, kHeadings, kNoCap);
  CHECK(short_beam->expected(1.0, 0.5, 0.0) == Approx(0.5).margin(quantum(0.5)));
}

TEST_CASE("A cone sees a small pillar off its axis that the beam misses", "[localizer]") {
  const PolygonMap map = aligned_room(true);
  const GridMap g = grid_of(map);
  const auto cone = ExpectedRangeTable::build(g, kAperture, kRange, kHeadings, kNoCap);
  const auto beam = ExpectedRangeTable::build(g, 0.0, kRange, kHeadings, kNoCap);
  const TPoint2D o = g.cell_center(g.cell_x(0.7), g.cell_y(0.55));
  // The pillar's nearest corner is about 9 degrees off the axis.
  const double pillar = reference_range(map, o, 0.0, kAperture, kRange);
  REQUIRE(pillar < 0.35);
  CHECK(cone->expected(o.x, o.y, 0.0) == Approx(pillar).margin(2 * kRes + quantum(kRange)));
  CHECK(beam->expected(o.x, o.y, 0.0) == Approx(2.0 - o.x).margin(kRes + quantum(kRange)));
}

TEST_CASE("Expected ranges match exact cone geometry at random poses", "[localizer]") {
  const PolygonMap map = aligned_room(true);
  const GridMap g = grid_of(map);
  const auto table = ExpectedRangeTable::build(g, kAperture, kRange, kHeadings, kNoCap);
  const auto beam = ExpectedRangeTable::build(g, 0.0, kRange, kHeadings, kNoCap);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> heading(0, kHeadings - 1);
  double worst_cone = 0;
  double worst_beam = 0;
  for (int i = 0; i < 200; ++i) {
    const TPoint2D p = random_free_centre(g, rng);
    const double h = heading_of(heading(rng));
    worst_cone = std::max(worst_cone, std::abs(table->expected(p.x, p.y, h) -
                                               reference_range(map, p, h, kAperture, kRange)));
    worst_beam = std::max(
        worst_beam, std::abs(beam->expected(p.x, p.y, h) - reference_range(map, p, h, 0, kRange)));
  }
  CHECK(worst_cone <= 2 * kRes + quantum(kRange));
  CHECK(worst_beam <= 2 * kRes + quantum(kRange));
}

TEST_CASE("Occupied cells and points outside the grid read zero", "[localizer]") {
  const GridMap g = grid_of(aligned_room(true));
  const auto table = ExpectedRangeTable::build(g, kAperture, 0.3, 8, kNoCap);
  CHECK(table->expected(1.01, 0.61, 0.0) == 0.0);  // inside the pillar
  CHECK(table->expected(-0.02, 0.5, 0.0) == 0.0);  // the margin around the room
  CHECK(table->expected(-5.0, 0.5, 0.0) == 0.0);   // off the grid
  CHECK(table->expected(1.0, 50.0, 0.0) == 0.0);   // off the grid
  CHECK(table->expected(std::nan(""), 0.5, 0.0) == 0.0);
  CHECK(table->expected(0.5, 0.5, 0.0) > 0.0);
}

TEST_CASE("A memory cap below the full table coarsens the stride and stays close", "[localizer]") {
  const PolygonMap map = aligned_room(false);
  const GridMap g = grid_of(map);
  const auto full = ExpectedRangeTable::build(g, 0.0, kRange, kHeadings, kNoCap);
  REQUIRE(full->stride() == 1);
  const auto coarse = ExpectedRangeTable::build(g, 0.0, kRange, kHeadings, full->bytes() / 2);
  CHECK(coarse->stride() > 1);
  CHECK(coarse->bytes() <= full->bytes() / 2);
  // Along the axes the answer moves with the sensor: by at most the distance to the sample.
  const double tolerance = (coarse->stride() + 1) * kRes + quantum(kRange);
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i) {
    const TPoint2D p = random_free_centre(g, rng);
    for (const int k : {0, kHeadings / 4, kHeadings / 2, 3 * kHeadings / 4}) {
      const double h = heading_of(k);
      CHECK(coarse->expected(p.x, p.y, h) ==
            Approx(reference_range(map, p, h, 0, kRange)).margin(tolerance));
    }
  }
}

TEST_CASE("A memory cap too small for any stride throws InputError", "[localizer]") {
  const GridMap g = grid_of(aligned_room(false));
  CHECK_THROWS_AS(ExpectedRangeTable::build(g, kAperture, kRange, kHeadings, 1), InputError);
  CHECK_THROWS_WITH(ExpectedRangeTable::build(g, kAperture, kRange, kHeadings, 1),
                    Catch::Contains("memory cap"));
  CHECK_THROWS_AS(ExpectedRangeTable::build(g, -1.0, kRange, kHeadings, kNoCap), InputError);
}

TEST_CASE("expected-range table: shared tables are reused for equal inputs only", "[localizer]") {
  const GridMap plain = grid_of(aligned_room(false));
  const GridMap again = grid_of(aligned_room(false));
  const GridMap pillar = grid_of(aligned_room(true));
  const auto a = ExpectedRangeTable::shared(plain, kAperture, kRange, kHeadings, kNoCap);
  // Another grid object with the same cells: the same table, not a second build.
  CHECK(ExpectedRangeTable::shared(again, kAperture, kRange, kHeadings, kNoCap) == a);
  // Different cells or parameters: a table of their own.
  const auto b = ExpectedRangeTable::shared(pillar, kAperture, kRange, kHeadings, kNoCap);
  CHECK(b != a);
  CHECK(ExpectedRangeTable::shared(plain, kAperture, kRange, kHeadings / 2, kNoCap) != a);
  // And the shared table answers as a fresh build does.
  const auto fresh = ExpectedRangeTable::build(pillar, kAperture, kRange, kHeadings, kNoCap);
  for (double x = 0.05; x < 2; x += 0.17) {
    for (double heading = -3; heading < 3; heading += 0.7)
      CHECK(b->expected(x, 0.55, heading) == fresh->expected(x, 0.55, heading));
  }
}

TEST_CASE("expected-range table: threads asking at once for a new table get one build",
          "[localizer]") {
  // Parameters no other test asks for, so that the table is new here.
  const GridMap g = grid_of(aligned_room(true));
  std::shared_ptr<const ExpectedRangeTable> first, second;
  std::thread a([&] { first = ExpectedRangeTable::shared(g, kAperture, 1.25, kHeadings, kNoCap); });
  std::thread b(
      [&] { second = ExpectedRangeTable::shared(g, kAperture, 1.25, kHeadings, kNoCap); });
  a.join();
  b.join();
  REQUIRE(first != nullptr);
  CHECK(first == second);
}

TEST_CASE("expected-range table: a shared build that fails fails every caller, and is retried",
          "[localizer]") {
  const GridMap g = grid_of(aligned_room(false));
  // A cap no stride fits.
  CHECK_THROWS_AS(ExpectedRangeTable::shared(g, kAperture, kRange, kHeadings, 64), InputError);
  CHECK_THROWS_AS(ExpectedRangeTable::shared(g, kAperture, kRange, kHeadings, 64), InputError);
}

TEST_CASE("expected-range table: tiles filled on demand answer as the whole table does",
          "[localizer]") {
  const GridMap g = grid_of(aligned_room(true));
  const auto whole = ExpectedRangeTable::build(g, kAperture, kRange, kHeadings, kNoCap);
  REQUIRE(whole->complete());
  const auto lazy = ExpectedRangeTable::on_demand(g, kAperture, kRange, kHeadings, kNoCap);
  CHECK_FALSE(lazy->complete());
  // Nothing filled before it is asked: only the index and the occupancy bits.
  const std::size_t empty = lazy->bytes();
  CHECK(empty < whole->bytes() / 10);

  // One corner asked for: a few tiles, not the room.
  CHECK(lazy->expected(0.05, 0.05, 1.0) == whole->expected(0.05, 0.05, 1.0));
  CHECK(lazy->bytes() > empty);
  CHECK(lazy->bytes() < whole->bytes() / 4);
  CHECK_FALSE(lazy->complete());

  // Two threads asking all over at once fill it to the same answers.
  const auto ask = [&](unsigned seed, int& differences) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(0, 2), y(0, 1), h(-std::numbers::pi, std::numbers::pi);
    for (int i = 0; i < 20000; ++i) {
      const double px = x(rng), py = y(rng), ph = h(rng);
      differences += lazy->expected(px, py, ph) != whole->expected(px, py, ph) ? 1 : 0;
    }
  };
  int diff_a = 0, diff_b = 0;
  std::thread a([&] { ask(1, diff_a); });
  std::thread b([&] { ask(2, diff_b); });
  a.join();
  b.join();
  CHECK(diff_a == 0);
  CHECK(diff_b == 0);
}

TEST_CASE("expected-range table: prepare fills the tiles round the points it is given",
          "[localizer]") {
  const GridMap g = grid_of(aligned_room(false));
  const auto lazy = ExpectedRangeTable::on_demand(g, kAperture, kRange, kHeadings, kNoCap);
  const std::size_t empty = lazy->bytes();
  lazy->prepare({{0.5, 0.5}});
  const std::size_t one = lazy->bytes();
  CHECK(one > empty);
  // The same again fills nothing more.
  lazy->prepare({{0.5, 0.5}});
  CHECK(lazy->bytes() == one);
  // Points on every cell of the room: every sample.
  std::vector<TPoint2D> everywhere;
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx)
      everywhere.push_back(g.cell_center(cx, cy));
  }
  lazy->prepare(everywhere);
  CHECK(lazy->complete());
  const auto whole = ExpectedRangeTable::build(g, kAperture, kRange, kHeadings, kNoCap);
  CHECK(lazy->bytes() == whole->bytes());
  for (const TPoint2D& p : everywhere)
    CHECK(lazy->expected(p.x, p.y, 0.3) == whole->expected(p.x, p.y, 0.3));
  // Points off the map or not numbers are ignored.
  CHECK_NOTHROW(lazy->prepare({{-50, 7}, {std::nan(""), 0.5}}));
}

TEST_CASE("expected-range table: prepare fills the samples asked for, not their tiles' others",
          "[localizer]") {
  const GridMap g = grid_of(aligned_room(false));
  const auto lazy = ExpectedRangeTable::on_demand(g, kAperture, kRange, kHeadings, kNoCap);
  const auto whole = ExpectedRangeTable::build(g, kAperture, kRange, kHeadings, kNoCap);
  // Scattered points, as a global draw's sensors stand: far fewer tiles than the room's.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0, 2), y(0, 1);
  std::vector<TPoint2D> scattered;
  for (int i = 0; i < 20; ++i)
    scattered.emplace_back(x(rng), y(rng));
  lazy->prepare(scattered);
  CHECK_FALSE(lazy->complete());
  CHECK(lazy->bytes() < whole->bytes() / 2);
  for (const TPoint2D& p : scattered) {
    for (const double h : {-2.0, 0.0, 1.5, 3.0})
      CHECK(lazy->expected(p.x, p.y, h) == whole->expected(p.x, p.y, h));
  }
}
