#include <catch2/catch.hpp>

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "hycar/functional/map_updater.h"
#include "support/sonar_robot.h"

using namespace hycar;
using functional::MapUpdateInput;
using functional::MapUpdater;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace {

constexpr double kCycle = 0.1;  // s
constexpr double kResolution = 0.01;

// A 2 x 2 m room with nothing in it: whatever the sonars meet inside is unmapped.
maps::PolygonMap empty_square_room() {
  maps::PolygonWithHoles p;
  p.outer = mrpt::math::TPolygon2D(std::vector<TPoint2D>{{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  return maps::PolygonMap({p});
}

const maps::GridMap& room_grid() {
  static const maps::GridMap grid = test::grid_of(empty_square_room(), kResolution, 0.05);
  return grid;
}

struct UnmappedBox {
  double x0, y0, x1, y1;
};

SensorMount mount_of(const localizer::RangeSensorMount& m) {
  return {m.id, 0, m.x, m.y, m.theta, m.aperture, m.min_range, m.max_range};
}

// One cycle of the paper's 16-sonar ring at `robot` (exact ranges) with boxes the map lacks,
// each reading flagged as the localizer's distance filter would flag it: shorter than the map
// alone explains.
MapUpdateInput observe(const TPose2D& robot, const std::vector<UnmappedBox>& boxes, double time) {
  const auto ring = test::sonar_ring();
  test::RangeSimulator map_only(empty_square_room(), ring), world(empty_square_room(), ring);
  for (const UnmappedBox& b : boxes)
    world.add_box(b.x0, b.y0, b.x1, b.y1);
  const auto expected = map_only.read(robot), actual = world.read(robot);
  MapUpdateInput in{time, robot, {}};
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const double r = actual[i].range;
    in.readings.push_back({mount_of(ring[i]), r, r < expected[i].range - 0.02});
  }
  return in;
}

// A single sonar straight ahead of the robot, as the ring's sensor 0.
SensorMount front_sonar() {
  return mount_of(test::sonar_ring()[0]);
}

MapUpdateInput one_reading(double time, const TPose2D& robot, double range, bool unmapped) {
  return {time, robot, {{front_sonar(), range, unmapped}}};
}

std::vector<TPoint2D> obstacle_centres(const deliberative::ObstacleOverlay& overlay) {
  const auto& g = room_grid();
  std::vector<TPoint2D> out;
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      if (overlay.is_obstacle(g.index(cx, cy)))
        out.push_back(g.cell_center(cx, cy));
    }
  }
  return out;
}

double farthest_from_box(const deliberative::ObstacleOverlay& overlay, const UnmappedBox& b) {
  double worst = 0;
  for (const TPoint2D& p : obstacle_centres(overlay))
    worst = std::max(worst, test::distance_to_box(p.x, p.y, b.x0, b.y0, b.x1, b.y1));
  return worst;
}

std::size_t cell_at(double x, double y) {
  const auto& g = room_grid();
  return g.index(g.cell_x(x), g.cell_y(y));
}

// A 20 cm box the map lacks, and a drive past it 20 cm from its south face.
constexpr UnmappedBox kBox{0.90, 0.90, 1.10, 1.10};

double drive_past(MapUpdater& updater, double time = 0) {
  for (int k = 0; k <= 120; ++k)
    updater.update(observe({0.30 + 0.01 * k, 0.70, 0}, {kBox}, time += kCycle));
  return time;
}

// Straight at the box's west face, from 60 to 30 cm, 1 cm a cycle.
double approach(MapUpdater& updater, double time = 0) {
  for (int k = 0; k <= 30; ++k)
    updater.update(observe({0.30 + 0.01 * k, 1.0, 0}, {kBox}, time += kCycle));
  return time;
}

}  // namespace

TEST_CASE("map updater: an unmapped box becomes overlay obstacles where it stands",
          "[functional]") {
  MapUpdater updater(room_grid(), {});
  approach(updater);
  const auto& overlay = updater.overlay();
  REQUIRE(overlay.obstacle_cell_count() > 0);
  // The face is found within a cell or two along the way the robot looks...
  CHECK(overlay.is_obstacle(cell_at(0.905, 1.0)));
  for (const TPoint2D& p : obstacle_centres(overlay)) {
    if (std::abs(p.y - 1.0) <= 0.03) {
      CHECK(p.x >= kBox.x0 - 2 * kResolution);
      CHECK(p.x <= kBox.x0 + 2 * kResolution);
    }
  }
  // ...and across it nothing strays beyond the arc cells beside the box that only one cone
  // sees (the class comment's ambiguity).
  CHECK(farthest_from_box(overlay, kBox) <= 0.10);
  // Inflated by the robot radius (5 cm): blocked 4 cm short of the face, not 8 cm.
  CHECK(overlay.blocks(cell_at(0.865, 1.0)));
  CHECK_FALSE(overlay.blocks(cell_at(0.825, 1.0)));
}

TEST_CASE("map updater: once the box is gone, readings through where it stood clear it",
          "[functional]") {
  MapUpdater updater(room_grid(), {});
  double time = drive_past(updater);
  REQUIRE(updater.overlay().obstacle_cell_count() > 0);
  int updates = 0;
  while (updater.overlay().obstacle_cell_count() > 0 && updates < 50) {
    updater.update(observe({1.0, 0.70, 0}, {}, time += kCycle));
    ++updates;
  }
  CHECK(updater.overlay().obstacle_cell_count() == 0);
  // Four clear passes take a saturated cell out; decay alone would need 48 cycles.
  CHECK(updates <= 5);
}

TEST_CASE("map updater: far echoes read long by the range noise leave a held obstacle in",
          "[functional]") {
  MapUpdater updater(room_grid(), {});
  double time = approach(updater);
  updater.hold_obstacles();
  REQUIRE(updater.overlay().is_obstacle(cell_at(0.905, 1.0)));
  // Backed off until the front sonar is 65 cm from the face, where the paper sonar's 5 % range
  // noise is 3 cm: echoes one standard deviation long, cycle after cycle, as a robot driving
  // away from a shut doorway sees it.
  const TPose2D far{kBox.x0 - 0.65 - front_sonar().x, 1.0, 0};
  for (int k = 0; k < 30; ++k) {
    MapUpdateInput in = observe(far, {kBox}, time += kCycle);
    for (auto& r : in.readings) {
      if (r.unmapped)
        r.range *= 1.05;
    }
    updater.update(in);
  }
  CHECK(updater.overlay().is_obstacle(cell_at(0.905, 1.0)));
}

TEST_CASE("map updater: forgetting empties the overlay and every cell's evidence", "[functional]") {
  MapUpdater updater(room_grid(), {});
  double time = drive_past(updater);
  updater.hold_obstacles();
  REQUIRE(updater.overlay().obstacle_cell_count() > 0);
  const auto version = updater.overlay().version();
  updater.forget();
  CHECK(updater.overlay().obstacle_cell_count() == 0);
  CHECK(updater.overlay().version() > version);
  CHECK_FALSE(updater.overlay().blocks(cell_at(0.865, 1.0)));
  CHECK(updater.log_odds(room_grid().cell_x(0.905), room_grid().cell_y(1.0)) == 0);
  // Nothing of the held cells lingers: the box seen again is found afresh, no sooner than a
  // new one would be (three consistent cycles to `enter`).
  const TPose2D facing{0.60, 1.0, 0};
  updater.update(observe(facing, {kBox}, time += kCycle));
  updater.update(observe(facing, {kBox}, time += kCycle));
  CHECK_FALSE(updater.overlay().is_obstacle(cell_at(0.905, 1.0)));
  updater.update(observe(facing, {kBox}, time += kCycle));
  CHECK(updater.overlay().is_obstacle(cell_at(0.905, 1.0)));
}

TEST_CASE("map updater: a box moving away leaves no trail", "[functional]") {
  MapUpdater updater(room_grid(), {});
  double time = 0;
  // 10 cm square receding from 27 to 66 cm ahead of the front sonar, 1 cm a cycle: where it
  // was lies inside the cone, short of the echo, and is seen through at once.
  const auto box_at = [](int k) {
    return UnmappedBox{0.60 + 0.01 * k, 0.95, 0.70 + 0.01 * k, 1.05};
  };
  // The farthest any obstacle lay behind the box on its track, over every cycle (beside the
  // track are the arcs' ambiguous ends).
  double trail = 0;
  for (int k = 0; k < 40; ++k) {
    updater.update(observe({0.30, 1.0, 0}, {box_at(k)}, time += kCycle));
    for (const TPoint2D& p : obstacle_centres(updater.overlay())) {
      if (p.y >= 0.95 && p.y <= 1.05)
        trail = std::max(trail, box_at(k).x0 - p.x);
    }
  }
  CHECK(updater.overlay().obstacle_cell_count() > 0);
  // The arc's near half (1.5 cm) plus the few cycles' travel a saturated cell takes to clear.
  CHECK(trail <= 0.05);
}

TEST_CASE("map updater: a box crossing in front of the robot leaves no trail", "[functional]") {
  MapUpdater updater(room_grid(), {});
  double time = 0;
  // 10 cm square, 35 cm ahead, moving 1 cm a cycle from 40 cm right of the robot to 40 cm left.
  const auto box_at = [](int k) {
    return UnmappedBox{0.85, 0.55 + 0.01 * k, 0.95, 0.65 + 0.01 * k};
  };
  constexpr int kCycles = 80;
  double trail = 0;
  for (int k = 0; k < kCycles; ++k) {
    updater.update(observe({0.50, 1.0, 0}, {box_at(k)}, time += kCycle));
    for (const TPoint2D& p : obstacle_centres(updater.overlay()))
      trail = std::max(trail, box_at(k).y0 - p.y);
  }
  const UnmappedBox box = box_at(kCycles - 1);
  REQUIRE(updater.overlay().obstacle_cell_count() > 0);
  // While the box stays in the cone that covers where it was, that cone's echo is the box and
  // cannot see through its old place: the trail is bounded by a cone's width there (30 degrees
  // at 40 cm, 21 cm); at the end nothing lies more than 10 cm behind it.
  CHECK(trail <= 0.21);
  for (const TPoint2D& p : obstacle_centres(updater.overlay()))
    CHECK(p.y >= box.y0 - 0.10);
}

TEST_CASE("map updater: echoes the map explains add no obstacle", "[functional]") {
  MapUpdater updater(room_grid(), {});
  double time = 0;
  // Round the empty room along a 1 m square, 1 cm a cycle.
  for (int side = 0; side < 4; ++side) {
    const double heading = side * std::numbers::pi / 2;
    TPose2D robot{side == 1 || side == 2 ? 1.5 : 0.5, side >= 2 ? 1.5 : 0.5, heading};
    for (int k = 0; k < 100; ++k) {
      robot.x += 0.01 * std::cos(heading);
      robot.y += 0.01 * std::sin(heading);
      updater.update(observe(robot, {}, time += kCycle));
      REQUIRE(updater.overlay().obstacle_cell_count() == 0);
    }
  }
  // The readings did reach the updater: the room is known empty along the way.
  CHECK(updater.log_odds(room_grid().cell_x(0.7), room_grid().cell_y(0.5)) < 0);
}

TEST_CASE("map updater: wall cells never become overlay obstacles", "[functional]") {
  MapUpdater updater(room_grid(), {});
  const auto& g = room_grid();
  double time = 0;
  // 37 cm from the east wall, every reading wrongly flagged: the arcs lie across the wall.
  for (int k = 0; k < 20; ++k) {
    auto in = observe({1.60, 1.0, 0}, {}, time += kCycle);
    for (auto& r : in.readings)
      r.unmapped = true;
    updater.update(in);
  }
  // The free cells just in front of the wall may take the echoes, the wall itself never.
  REQUIRE(updater.overlay().obstacle_cell_count() > 0);
  for (const TPoint2D& p : obstacle_centres(updater.overlay()))
    CHECK(g.is_free(g.cell_x(p.x), g.cell_y(p.y)));
  CHECK(updater.log_odds(g.cell_x(2.005), g.cell_y(1.0)) == 0);
}

TEST_CASE("map updater: hysteresis keeps a spurious echo out and a fading obstacle in",
          "[functional]") {
  MapUpdater updater(room_grid(), {});
  const TPose2D robot{0.50, 1.0, 0};
  // The front sonar sits at x 0.53: an echo at 0.40 lies on the arc through x 0.93.
  const std::size_t arc = cell_at(0.93, 1.0);
  const int ax = room_grid().cell_x(0.93), ay = room_grid().cell_y(1.0);
  updater.update(one_reading(0.1, robot, 0.40, true));
  CHECK(updater.overlay().obstacle_cell_count() == 0);
  CHECK(updater.log_odds(ax, ay) == Approx(updater.options().hit));
  // One spurious echo, then the cone sees through: nothing was ever an obstacle.
  updater.update(one_reading(0.2, robot, 0.90, false));
  CHECK(updater.overlay().obstacle_cell_count() == 0);
  CHECK(updater.log_odds(ax, ay) < 0.5);

  // Echoes that persist make it in on the third cycle...
  updater.update(one_reading(0.3, robot, 0.40, true));
  updater.update(one_reading(0.4, robot, 0.40, true));
  CHECK_FALSE(updater.overlay().is_obstacle(arc));
  updater.update(one_reading(0.5, robot, 0.40, true));
  CHECK(updater.overlay().is_obstacle(arc));
  // ...and clear passes that take it below `enter`, but not below `leave`, leave it in.
  updater.update(one_reading(0.6, robot, 0.90, false));
  updater.update(one_reading(0.7, robot, 0.90, false));
  CHECK(updater.log_odds(ax, ay) < updater.options().enter);
  CHECK(updater.log_odds(ax, ay) > updater.options().leave);
  CHECK(updater.overlay().is_obstacle(arc));
}

TEST_CASE("map updater: evidence with no new readings fades to unknown", "[functional]") {
  MapUpdater updater(room_grid(), {});
  const TPose2D robot{0.50, 1.0, 0};
  const int ax = room_grid().cell_x(0.93), ay = room_grid().cell_y(1.0);
  const int fx = room_grid().cell_x(0.73);  // inside the cone, short of the echo
  for (int k = 1; k <= 5; ++k)
    updater.update(one_reading(0.1 * k, robot, 0.40, true));
  const auto& o = updater.options();
  REQUIRE(updater.log_odds(ax, ay) == Approx(o.max_log_odds));
  REQUIRE(updater.log_odds(fx, ay) == Approx(o.min_log_odds));
  REQUIRE(updater.overlay().obstacle_cell_count() > 0);

  const auto quiet = [&](double time) { updater.update({time, robot, {}}); };
  quiet(1.5);
  CHECK(updater.log_odds(ax, ay) == Approx(o.max_log_odds - o.decay_per_second));
  CHECK(updater.log_odds(fx, ay) == Approx(o.min_log_odds + o.decay_per_second));
  // Out of the overlay once below `leave`: (3.0 - 0.6) / 0.5 = 4.8 s after the last echo.
  quiet(0.5 + 4.7);
  CHECK(updater.overlay().obstacle_cell_count() > 0);
  quiet(0.5 + 4.9);
  CHECK(updater.overlay().obstacle_cell_count() == 0);
  // And then back to unknown, neither occupied nor free.
  quiet(0.5 + 7.0);
  CHECK(updater.log_odds(ax, ay) == 0);
  CHECK(updater.log_odds(fx, ay) == 0);
}

TEST_CASE("map updater: the snapshot is re-made only when the overlay changed", "[functional]") {
  MapUpdater updater(room_grid(), {});
  const TPose2D robot{0.50, 1.0, 0};
  const auto empty = updater.snapshot();
  CHECK(updater.snapshot() == empty);
  // Free evidence alone changes no overlay cell.
  CHECK_FALSE(updater.update(one_reading(0.1, robot, 0.20, false)));
  CHECK(updater.snapshot() == empty);

  updater.update(one_reading(0.2, robot, 0.40, true));
  updater.update(one_reading(0.3, robot, 0.40, true));
  CHECK(updater.update(one_reading(0.4, robot, 0.40, true)));
  const auto seen = updater.snapshot();
  CHECK(seen != empty);
  CHECK(seen->version() > empty->version());
  CHECK(seen->obstacle_cell_count() == updater.overlay().obstacle_cell_count());
  // Readers of the old snapshot keep what they had.
  CHECK(empty->obstacle_cell_count() == 0);

  // A cycle that moves evidence but crosses no threshold publishes nothing new.
  CHECK_FALSE(updater.update(one_reading(0.5, robot, 0.40, true)));
  CHECK(updater.snapshot() == seen);
  CHECK(updater.snapshot()->version() == seen->version());
}

TEST_CASE("map updater: inconsistent options are refused", "[functional]") {
  MapUpdater::Options o;
  o.leave = o.enter;
  CHECK_THROWS_AS(MapUpdater(room_grid(), o), std::invalid_argument);
  o = {};
  o.clear = 0.1;
  CHECK_THROWS_AS(MapUpdater(room_grid(), o), std::invalid_argument);
  o = {};
  o.held_clear_margin = 1;
  CHECK_THROWS_AS(MapUpdater(room_grid(), o), std::invalid_argument);
  CHECK_NOTHROW(MapUpdater(room_grid(), {}));
}
