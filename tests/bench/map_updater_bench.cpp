// Speed of the functional layer's map updater. Target: one update well under 0.2 ms (the
// controller's whole cycle has 1 ms) for the paper's robot, 16 sonars of 30 degrees reading up
// to 1 m, on the Trinity arena at 1 cm.
//
// The robot drives up and down the central hallway past two carts the map lacks, so that every
// update mixes echoes the map explains, unmapped echoes, and readings that met nothing, and the
// overlay keeps gaining and losing cells. Readings are computed beforehand (rays 1 degree apart
// across each cone, marched over the grid, against the carts as discs): the benchmark times
// the update and the snapshot a controller would publish, then the update alone.
#include <catch2/catch.hpp>

#include <mrpt/math/TPose2D.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <vector>

#include "hycar/functional/map_updater.h"
#include "hycar/maps/environment.h"

using namespace hycar;

namespace {

constexpr int kRingSonars = 16;
constexpr double kSonarRange = 1.0;
constexpr double kCycle = 0.1;  // s
constexpr double kCartRadius = 0.04;
const mrpt::math::TPoint2D kCarts[] = {{1.10, 0.90}, {1.10, 1.60}};

std::vector<SensorMount> sonar_ring() {
  std::vector<SensorMount> ring;
  for (int i = 0; i < kRingSonars; ++i) {
    const double a = 2 * std::numbers::pi * i / kRingSonars;
    ring.push_back({i, 0, 0.03 * std::cos(a), 0.03 * std::sin(a), a, 30 * std::numbers::pi / 180,
                    0.01, kSonarRange});
  }
  return ring;
}

// Distance along a ray to the first cell that is not free, in half-centimetre steps.
double march(const maps::GridMap& grid, double x, double y, double a) {
  for (double r = 0; r < kSonarRange; r += 0.005) {
    const int cx = grid.cell_x(x + r * std::cos(a)), cy = grid.cell_y(y + r * std::sin(a));
    if (!grid.inside(cx, cy) || !grid.is_free(cx, cy))
      return r;
  }
  return kSonarRange;
}

// Distance along a ray to a disc, or kSonarRange when the ray misses it.
double to_disc(const mrpt::math::TPoint2D& c, double x, double y, double a) {
  const double ux = std::cos(a), uy = std::sin(a);
  const double along = (c.x - x) * ux + (c.y - y) * uy;
  const double off = (c.x - x) * uy - (c.y - y) * ux;
  if (along <= 0 || std::abs(off) >= kCartRadius)
    return kSonarRange;
  return along - std::sqrt(kCartRadius * kCartRadius - off * off);
}

functional::MapUpdateInput frame(const maps::GridMap& grid, const std::vector<SensorMount>& ring,
                                 const mrpt::math::TPose2D& pose) {
  functional::MapUpdateInput in;
  in.pose = pose;
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  for (const SensorMount& m : ring) {
    const double x = pose.x + c * m.x - s * m.y, y = pose.y + s * m.x + c * m.y;
    double wall = kSonarRange, cart = kSonarRange;
    for (int k = -15; k <= 15; ++k) {
      const double a = pose.phi + m.theta + k * std::numbers::pi / 180;
      wall = std::min(wall, march(grid, x, y, a));
      for (const auto& cart_at : kCarts)
        cart = std::min(cart, to_disc(cart_at, x, y, a));
    }
    // As the localizer's distance filter would: an echo shorter than the map explains.
    in.readings.push_back({m, std::min(wall, cart), cart < wall - 0.02});
  }
  return in;
}

// Up the hallway and back, 1 cm a cycle.
std::vector<mrpt::math::TPose2D> hallway_run() {
  std::vector<mrpt::math::TPose2D> poses;
  for (double y = 0.30; y <= 2.20; y += 0.01)
    poses.push_back({0.92, y, std::numbers::pi / 2});
  for (double y = 2.20; y >= 0.30; y -= 0.01)
    poses.push_back({0.92, y, -std::numbers::pi / 2});
  return poses;
}

}  // namespace

TEST_CASE("map updater: one update on the Trinity arena at 1 cm, 16 sonars",
          "[bench][functional]") {
  const auto env = maps::Environment::build(
      std::filesystem::path(HYCAR_SOURCE_DIR) / "maps/trinity.dxf", {}, false);
  const auto ring = sonar_ring();
  std::vector<functional::MapUpdateInput> frames;
  int unmapped = 0;
  for (const auto& pose : hallway_run()) {
    frames.push_back(frame(env.grid, ring, pose));
    for (const auto& r : frames.back().readings)
      unmapped += r.unmapped ? 1 : 0;
  }
  std::printf("\n%zu frames, %d unmapped readings of %zu\n", frames.size(), unmapped,
              frames.size() * kRingSonars);

  functional::MapUpdater updater(env.grid, {});
  std::size_t next = 0;
  double time = 0;
  std::size_t most_obstacles = 0;
  BENCHMARK("update + snapshot: 16 sonars, 30 deg, 1 m, 1 cm grid") {
    auto& in = frames[next++ % frames.size()];
    in.time = time += kCycle;
    updater.update(in);
    most_obstacles = std::max(most_obstacles, updater.overlay().obstacle_cell_count());
    return updater.snapshot();
  };
  BENCHMARK("update alone") {
    auto& in = frames[next++ % frames.size()];
    in.time = time += kCycle;
    return updater.update(in);
  };
  std::printf("most overlay cells at once: %zu\n", most_obstacles);
}
