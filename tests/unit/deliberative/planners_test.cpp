#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/deliberative/global_planner.h"
#include "hycar/deliberative/path_geometry.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/maps/environment.h"
#include "support/planning_maps.h"

namespace fs = std::filesystem;
using namespace hycar;
using deliberative::PlannerOptions;
using deliberative::PlannerType;
using mrpt::math::TPoint2D;

namespace {

using hycar::test::trinity_planning_map;

const std::shared_ptr<const deliberative::PlanningMap>& office_planning_map() {
  static const auto map = test::planning_map("maps/office.dxf", "config/office.ini");
  return map;
}

std::unique_ptr<deliberative::GlobalPlanner> make(
    PlannerType t, const std::shared_ptr<const deliberative::PlanningMap>& map) {
  PlannerOptions o;
  o.type = t;
  return deliberative::GlobalPlanner::create(o, map);
}

// A random passable cell's centre, drawn uniformly over the passable cells.
TPoint2D random_free(const deliberative::PlanningMap& map, std::mt19937& rng,
                     const deliberative::ObstacleOverlay* overlay = nullptr) {
  const auto& g = map.grid();
  std::uniform_int_distribution<std::size_t> cell(0, g.cell_count() - 1);
  for (;;) {
    const std::size_t c = cell(rng);
    if (map.passable(c, overlay))
      return map.cell_centre(static_cast<std::uint32_t>(c));
  }
}

// Every leg of a found path stays in passable cells.
void check_legs(const deliberative::PlanningMap& map, const deliberative::Path& p,
                const deliberative::ObstacleOverlay* overlay = nullptr) {
  for (std::size_t i = 1; i < p.waypoints.size(); ++i)
    CHECK(deliberative::segment_clear(map, overlay, p.waypoints[i - 1], p.waypoints[i]));
}

void property_check(const std::shared_ptr<const deliberative::PlanningMap>& map, int pairs,
                    unsigned seed, const deliberative::ObstacleOverlay* overlay_raw,
                    std::shared_ptr<const deliberative::ObstacleOverlay> overlay) {
  auto hierarchical = make(PlannerType::Hierarchical, map);
  auto astar = make(PlannerType::Astar, map);
  std::mt19937 rng(seed);
  int found = 0;
  double worst = 0;
  for (int i = 0; i < pairs; ++i) {
    const TPoint2D a = random_free(*map, rng, overlay_raw), b = random_free(*map, rng, overlay_raw);
    const auto h = hierarchical->plan({a, b, overlay});
    const auto s = astar->plan({a, b, overlay});
    INFO("pair " << i << ": (" << a.x << ", " << a.y << ") -> (" << b.x << ", " << b.y << ")");
    REQUIRE(h.found == s.found);
    if (!s.found)
      continue;
    ++found;
    CHECK(h.length_m <= 1.05 * s.length_m + 1e-9);
    worst = std::max(worst, h.length_m / std::max(s.length_m, 1e-9));
    check_legs(*map, h, overlay_raw);
    CHECK(h.waypoints.front().x == a.x);
    CHECK(h.waypoints.back().y == b.y);
  }
  INFO("worst length ratio " << worst);
  CHECK(found > 0);
}

}  // namespace

TEST_CASE(
    "planners: hierarchical finds a path exactly when A* does, within 5 % of its length "
    "(trinity)",
    "[deliberative]") {
  property_check(trinity_planning_map(), 300, 11, nullptr, nullptr);
}

TEST_CASE(
    "planners: hierarchical finds a path exactly when A* does, within 5 % of its length "
    "(office)",
    "[deliberative]") {
  property_check(office_planning_map(), 60, 12, nullptr, nullptr);
}

TEST_CASE("planners: the same holds with unmapped obstacles in the overlay", "[deliberative]") {
  // Boxes dropped at random into the office's corridors and rooms, some closing doorways.
  auto overlay = std::make_shared<deliberative::ObstacleOverlay>(office_planning_map()->grid());
  std::mt19937 rng(5);
  for (int i = 0; i < 40; ++i) {
    const TPoint2D c = random_free(*office_planning_map(), rng);
    overlay->add_box({c.x - 0.6, c.y - 0.6}, {c.x + 0.6, c.y + 0.6});
  }
  property_check(office_planning_map(), 40, 13, overlay.get(), overlay);
}

TEST_CASE("planners: an overlay that closes the short way makes the route go round the island",
          "[deliberative]") {
  const auto& map = trinity_planning_map();
  const TPoint2D start{2.23, 1.14}, goal{2.3, 2.3};
  auto hierarchical = make(PlannerType::Hierarchical, map);
  const auto open = hierarchical->plan({start, goal, nullptr});
  REQUIRE(open.found);
  // The right-hand hallway, closed from wall to wall.
  auto overlay = std::make_shared<deliberative::ObstacleOverlay>(map->grid());
  overlay->add_box({1.95, 1.75}, {2.5, 1.85});
  const auto closed = hierarchical->plan({start, goal, overlay});
  REQUIRE(closed.found);
  check_legs(*map, closed, overlay.get());
  CHECK(closed.length_m > open.length_m + 0.3);
  // Round by the middle corridor, west of the island room.
  const bool west = std::any_of(closed.waypoints.begin(), closed.waypoints.end(),
                                [](const TPoint2D& p) { return p.x < 1.25; });
  CHECK(west);
  auto astar = make(PlannerType::Astar, map);
  const auto reference = astar->plan({start, goal, overlay});
  REQUIRE(reference.found);
  CHECK(closed.length_m <= 1.05 * reference.length_m);
}

TEST_CASE("planners: a portal the overlay closes leaves the region graph", "[deliberative]") {
  const auto& map = trinity_planning_map();
  // Room 3's doorway: the one portal into that region, closed across its whole width.
  int room3 = -1;
  for (const auto& r : map->topology().regions()) {
    if (r.label == "Room 3")
      room3 = r.id;
  }
  REQUIRE(room3 >= 0);
  const auto& ports = map->region_portals(room3);
  REQUIRE(ports.size() == 1);
  const auto& seg = map->portals()[static_cast<std::size_t>(ports.front())].segment;
  auto overlay = std::make_shared<deliberative::ObstacleOverlay>(map->grid());
  overlay->add_box(
      {std::min(seg.point1.x, seg.point2.x) - 0.02, std::min(seg.point1.y, seg.point2.y) - 0.02},
      {std::max(seg.point1.x, seg.point2.x) + 0.02, std::max(seg.point1.y, seg.point2.y) + 0.02});
  CHECK(map->portal_open(ports.front(), nullptr));
  CHECK_FALSE(map->portal_open(ports.front(), overlay.get()));
  auto hierarchical = make(PlannerType::Hierarchical, map);
  const auto p = hierarchical->plan({{2.23, 1.14}, {1.85, 0.44}, overlay});
  CHECK_FALSE(p.found);
  CHECK_THAT(p.reason, Catch::Matchers::Contains("Room 3"));
  CHECK_THAT(p.reason, Catch::Matchers::Contains("cut off"));
}

TEST_CASE("planners: the MRPT reference finds a path exactly when A* does", "[deliberative]") {
  const auto& map = trinity_planning_map();
  auto mrpt = make(PlannerType::Mrpt, map);
  auto astar = make(PlannerType::Astar, map);
  std::mt19937 rng(3);
  for (int i = 0; i < 20; ++i) {
    const TPoint2D a = random_free(*map, rng), b = random_free(*map, rng);
    const auto m = mrpt->plan({a, b, nullptr});
    const auto s = astar->plan({a, b, nullptr});
    REQUIRE(m.found == s.found);
    // Lengths are not compared: MRPT's wavefront path, shortcut alike, came out up to 40 %
    // longer or a few per cent shorter than A*'s on these pairs.
    if (s.found)
      CHECK(m.length_m > 0);
  }
}

TEST_CASE("planners: a plan is the same whatever was planned before", "[deliberative]") {
  auto h1 = make(PlannerType::Hierarchical, trinity_planning_map());
  auto h2 = make(PlannerType::Hierarchical, trinity_planning_map());
  const TPoint2D a{2.23, 1.14}, b{0.15, 0.15};
  (void)h1->plan({{0.15, 2.3}, {2.3, 0.15}, nullptr});
  const auto p1 = h1->plan({a, b, nullptr});
  const auto p2 = h2->plan({a, b, nullptr});
  CHECK(p1.cells == p2.cells);
  CHECK(p1.region_route == p2.region_route);
}
