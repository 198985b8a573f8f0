// Expected-range tables on a large floor (issue 26, "Large floors"): a 95 x 59 m office floor at
// 5 cm, about 5 500 m2 free, a person-sized robot's 16 sonars of 30 degrees to 3 m, 72
// headings. The anchor is the whole table, which every run built (or read) before its first
// cycle until tables were filled on demand, and which a global start filled until they were
// filled by sample; against it, the samples a first cycle from a known start fills, those a
// global draw's first cycle fills, and the whole table read from the cache.
// Run: ./build/bin/hycar_bench "[floor]" --benchmark-samples 3
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <vector>

#include "hycar/localizer/expected_range_table.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/environment.h"
#include "scratch.h"

using hycar::localizer::ExpectedRangeTable;

namespace {

constexpr double kWidth = 95, kHeight = 59;
constexpr double kRoom = 6, kDoor = 1;
constexpr double kAperture = 30 * std::numbers::pi / 180, kRange = 3.0;
constexpr int kHeadings = 72;
constexpr std::size_t kCap = std::size_t{1} << 30;

// Three bands of 6 m rooms with their doors on two 3 m corridors, two of the rooms' blocks left
// open as halls, single-line walls.
void write_floor(const std::filesystem::path& path) {
  hycar::maps::DxfWriter w(6);
  const auto wall = [&](double x0, double y0, double x1, double y1) {
    w.line("WALLS", x0, y0, x1, y1);
  };
  wall(0, 0, kWidth, 0);
  wall(kWidth, 0, kWidth, kHeight);
  wall(kWidth, kHeight, 0, kHeight);
  wall(0, kHeight, 0, 0);
  struct Band {
    double y0, y1;
    bool door_below, door_above;
    double hall_x0, hall_x1;  // rooms left out
  };
  const Band bands[] = {
      {0, 18, false, true, 0, 0}, {21, 38, true, true, 20, 40}, {41, kHeight, true, false, 60, 84}};
  for (const Band& b : bands) {
    for (double x = 0; x + kRoom <= kWidth; x += kRoom) {
      if (x >= b.hall_x0 && x < b.hall_x1)
        continue;
      wall(x, b.y0, x, b.y1);
      for (const double y : {b.y0, b.y1}) {
        if ((y == b.y0 && b.door_below) || (y == b.y1 && b.door_above)) {
          wall(x, y, x + (kRoom - kDoor) / 2, y);
          wall(x + (kRoom + kDoor) / 2, y, x + kRoom, y);
        }
      }
    }
    wall(kWidth, b.y0, kWidth, b.y1);
  }
  w.save(path);
}

// A known start's first cloud: 1000 particles within 10 cm of a corridor pose.
std::vector<mrpt::math::TPoint2D> start_cloud() {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 0.1);
  std::vector<mrpt::math::TPoint2D> points;
  for (int i = 0; i < 1000; ++i)
    points.emplace_back(10 + n(rng), 19.5 + n(rng));
  return points;
}

// A global draw's first cloud: 10 000 particles on free cells all over the floor, as the
// localizer sizes a draw for this floor (160 000 readings of 16 sonars).
std::vector<mrpt::math::TPoint2D> global_cloud(const hycar::maps::GridMap& grid) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> cx(0, grid.width() - 1), cy(0, grid.height() - 1);
  std::vector<mrpt::math::TPoint2D> points;
  while (points.size() < 10000) {
    const int x = cx(rng), y = cy(rng);
    if (grid.is_free(x, y))
      points.push_back(grid.cell_center(x, y));
  }
  return points;
}

// Where the 16 sonars of a person-sized robot stand for each particle: round its body, 0.19 m
// out, the robot turned as the particle's index says.
std::vector<mrpt::math::TPoint2D> sensors_of(const std::vector<mrpt::math::TPoint2D>& cloud) {
  std::vector<mrpt::math::TPoint2D> at;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double turn = static_cast<double>(i % 360) * std::numbers::pi / 180;
    for (int k = 0; k < 16; ++k) {
      const double a = turn + k * std::numbers::pi / 8;
      at.emplace_back(cloud[i].x + 0.19 * std::cos(a), cloud[i].y + 0.19 * std::sin(a));
    }
  }
  return at;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("expected-range tables on a 95 x 59 m floor at 5 cm", "[bench][localizer][floor]") {
  const auto dxf = hycar::test::scratch("floor95.dxf");
  write_floor(dxf);
  hycar::maps::MapsConfig config;
  config.grid.resolution = 0.05;
  const auto env = hycar::maps::Environment::build(dxf, config, false);
  std::filesystem::remove(dxf);
  const auto& grid = env.grid;
  std::printf("floor: %d x %d cells, %.0f m2 free\n", grid.width(), grid.height(),
              grid.free_cell_count() * grid.resolution() * grid.resolution());

  auto t0 = std::chrono::steady_clock::now();
  const auto whole = ExpectedRangeTable::build(grid, kAperture, kRange, kHeadings, kCap);
  std::printf("whole table: %.2f s, %.1f MiB\n", seconds_since(t0), whole->bytes() / 1048576.0);

  const auto cloud = sensors_of(start_cloud());
  t0 = std::chrono::steady_clock::now();
  const auto local = ExpectedRangeTable::on_demand(grid, kAperture, kRange, kHeadings, kCap);
  local->prepare(cloud);
  std::printf("known start's samples: %.3f s, %.2f MiB (same answers: %s)\n", seconds_since(t0),
              local->bytes() / 1048576.0,
              local->expected(10.1, 19.4, 0.3) == whole->expected(10.1, 19.4, 0.3) ? "yes" : "NO");
  const auto global = sensors_of(global_cloud(grid));
  t0 = std::chrono::steady_clock::now();
  const auto drawn = ExpectedRangeTable::on_demand(grid, kAperture, kRange, kHeadings, kCap);
  drawn->prepare(global);
  int differ = 0;
  for (const auto& p : global)
    differ += drawn->expected(p.x, p.y, 1.0) != whole->expected(p.x, p.y, 1.0) ? 1 : 0;
  std::printf("global draw's samples: %.3f s, %.1f MiB (answers differing: %d)\n",
              seconds_since(t0), drawn->bytes() / 1048576.0, differ);

  const auto cache = hycar::test::scratch("tables");
  {
    const auto kept =
        ExpectedRangeTable::on_demand(grid, kAperture, kRange, kHeadings, kCap, cache);
    kept->fill_all();  // written to the cache as its last tile goes in
  }
  t0 = std::chrono::steady_clock::now();
  const auto warm = ExpectedRangeTable::on_demand(grid, kAperture, kRange, kHeadings, kCap, cache);
  warm->fill_all();
  std::printf("whole table from the cache: %.2f s\n", seconds_since(t0));

  BENCHMARK("anchor: the whole table, filled on all cores") {
    return ExpectedRangeTable::build(grid, kAperture, kRange, kHeadings, kCap)->bytes();
  };
  BENCHMARK("the samples of a known start's first cycle") {
    const auto t = ExpectedRangeTable::on_demand(grid, kAperture, kRange, kHeadings, kCap);
    t->prepare(cloud);
    return t->bytes();
  };
  BENCHMARK("the samples of a global draw's first cycle") {
    const auto t = ExpectedRangeTable::on_demand(grid, kAperture, kRange, kHeadings, kCap);
    t->prepare(global);
    return t->bytes();
  };
  BENCHMARK("the whole table read from the cache") {
    const auto t = ExpectedRangeTable::on_demand(grid, kAperture, kRange, kHeadings, kCap, cache);
    t->fill_all();
    return t->bytes();
  };
  std::filesystem::remove_all(cache);
}
