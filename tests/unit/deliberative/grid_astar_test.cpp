#include <catch2/catch.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "hycar/deliberative/grid_astar.h"

using hycar::deliberative::GridAstar;

namespace {

// Plain Dijkstra with the same moves and integer costs: the reference A* must match.
std::int64_t dijkstra_cost(const std::vector<std::uint8_t>& free, int w, int h, std::uint32_t start,
                           std::uint32_t goal) {
  const auto inf = std::numeric_limits<std::int64_t>::max();
  std::vector<std::int64_t> d(free.size(), inf);
  using E = std::pair<std::int64_t, std::uint32_t>;
  std::priority_queue<E, std::vector<E>, std::greater<>> q;
  d[start] = 0;
  q.push({0, start});
  while (!q.empty()) {
    const auto [c, u] = q.top();
    q.pop();
    if (c > d[u])
      continue;
    const int x = static_cast<int>(u % w), y = static_cast<int>(u / w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h)
          continue;
        const auto n = static_cast<std::uint32_t>(ny * w + nx);
        if (!free[n])
          continue;
        if (dx != 0 && dy != 0 &&
            (!free[static_cast<std::size_t>(y * w + nx)] ||
             !free[static_cast<std::size_t>(ny * w + x)]))
          continue;
        const std::int64_t step = dx != 0 && dy != 0 ? GridAstar::kDiagonal : GridAstar::kStraight;
        if (c + step < d[n]) {
          d[n] = c + step;
          q.push({d[n], n});
        }
      }
    }
  }
  return d[goal];
}

}  // namespace

TEST_CASE("grid A*: its cost equals plain Dijkstra's on random grids", "[deliberative]") {
  std::mt19937 rng(7);
  int found = 0, unreachable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 5 + static_cast<int>(rng() % 40), h = 5 + static_cast<int>(rng() % 40);
    const double density = 0.1 + 0.35 * (rng() % 100) / 100.0;
    std::vector<std::uint8_t> free(static_cast<std::size_t>(w) * h);
    std::bernoulli_distribution blocked(density);
    for (auto& c : free)
      c = blocked(rng) ? 0 : 1;
    const auto start = static_cast<std::uint32_t>(rng() % free.size());
    const auto goal = static_cast<std::uint32_t>(rng() % free.size());
    free[start] = free[goal] = 1;
    GridAstar astar(w, h);
    const auto path = astar.search(start, goal, [&](std::uint32_t c) { return free[c] != 0; });
    const std::int64_t reference = dijkstra_cost(free, w, h, start, goal);
    if (reference == std::numeric_limits<std::int64_t>::max()) {
      CHECK_FALSE(path.found);
      ++unreachable;
      continue;
    }
    REQUIRE(path.found);
    ++found;
    CHECK(path.cost ==
          Approx(static_cast<double>(reference) / GridAstar::kStraight).epsilon(1e-12));
    // The cells form a valid chain of free neighbours from start to goal.
    REQUIRE(path.cells.front() == start);
    REQUIRE(path.cells.back() == goal);
    for (std::size_t i = 1; i < path.cells.size(); ++i) {
      const int ax = static_cast<int>(path.cells[i - 1] % w),
                ay = static_cast<int>(path.cells[i - 1] / w);
      const int bx = static_cast<int>(path.cells[i] % w), by = static_cast<int>(path.cells[i] / w);
      CHECK(std::max(std::abs(ax - bx), std::abs(ay - by)) == 1);
      CHECK(free[path.cells[i]] == 1);
    }
  }
  // Both outcomes were exercised.
  CHECK(found > 100);
  CHECK(unreachable > 10);
}

TEST_CASE("grid A*: a second search on the same workspace is unaffected by the first",
          "[deliberative]") {
  const int w = 30, h = 20;
  std::vector<std::uint8_t> free(static_cast<std::size_t>(w) * h, 1);
  for (int y = 0; y < 15; ++y)
    free[static_cast<std::size_t>(y * w + 15)] = 0;  // a wall with a gap at the top
  GridAstar astar(w, h);
  const auto pass = [&](std::uint32_t c) { return free[c] != 0; };
  const auto first = astar.search(0, static_cast<std::uint32_t>(w - 1), pass);
  const auto again = astar.search(0, static_cast<std::uint32_t>(w - 1), pass);
  REQUIRE(first.found);
  CHECK(again.cells == first.cells);
  CHECK(again.expanded == first.expanded);
  // Round the wall's end at y = 15: up 15 and across 29, at least.
  CHECK(first.cost > 29.0);
}
