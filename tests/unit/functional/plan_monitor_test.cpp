#include <catch2/catch.hpp>

#include <memory>

#include "hycar/config/config_file.h"
#include "hycar/deliberative/obstacle_overlay.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/functional/plan_monitor.h"
#include "hycar/maps/environment.h"
#include "support/planning_maps.h"

using hycar::deliberative::ObstacleOverlay;
using hycar::deliberative::PlanningMap;
using hycar::functional::PlanMonitor;
using hycar::functional::PlanMonitorOptions;
using hycar::test::trinity_planning_map;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace {

// An L along the right hallway from the start pose up, then left along the top hallway.
const std::vector<TPoint2D> kPath = {{2.23, 1.14}, {2.23, 2.23}, {1.00, 2.23}};

}  // namespace

TEST_CASE("plan monitor: the near target runs ahead along the plan, round the corner",
          "[functional]") {
  PlanMonitorOptions o;
  o.lookahead = 0.10;
  PlanMonitor m(o, trinity_planning_map());
  CHECK_FALSE(m.update({2.23, 1.14, 0}, nullptr, 0).target);  // no plan yet
  m.follow(kPath, 0);
  auto r = m.update({2.23, 1.50, 1.57}, nullptr, 1);
  REQUIRE(r.target);
  CHECK(r.target->x == Approx(2.23));
  CHECK(r.target->y == Approx(1.60));
  CHECK(r.remaining_m == Approx(0.73 + 1.23));
  CHECK_FALSE(r.goal_reached);
  // 5 cm before the corner the target is 5 cm past it, on the second leg.
  r = m.update({2.23, 2.18, 1.57}, nullptr, 2);
  CHECK(r.target->x == Approx(2.18));
  CHECK(r.target->y == Approx(2.23));
  CHECK(r.waypoint == 1);
}

TEST_CASE("plan monitor: progress never goes back along the plan", "[functional]") {
  PlanMonitor m(PlanMonitorOptions{}, trinity_planning_map());
  m.follow(kPath, 0);
  m.update({2.23, 2.23, 0}, nullptr, 1);
  m.update({1.80, 2.23, 3.14}, nullptr, 2);
  // Pushed back near the first leg, it still projects onto the second.
  const auto r = m.update({2.20, 2.10, 3.14}, nullptr, 3);
  CHECK(r.waypoint == 2);
  CHECK(r.remaining_m <= 1.23);
}

TEST_CASE("plan monitor: an estimate a millimetre back along the leg keeps the robot on it",
          "[functional]") {
  PlanMonitorOptions o;
  o.lookahead = 0.10;
  PlanMonitor m(o, trinity_planning_map());
  m.follow(kPath, 0);
  m.update({2.23, 1.1405, 1.57}, nullptr, 1);
  // Behind its last projection: not on to the second leg, 1.09 m ahead.
  const auto r = m.update({2.23, 1.1395, 1.57}, nullptr, 2);
  CHECK(r.waypoint == 1);
  REQUIRE(r.target);
  CHECK(r.target->x == Approx(2.23));
  CHECK(r.target->y == Approx(1.2405));
  CHECK(r.remaining_m == Approx(1.09 - 0.0005 + 1.23));
}

TEST_CASE("plan monitor: the goal within tolerance is reached", "[functional]") {
  PlanMonitorOptions o;
  o.goal_tolerance = 0.05;
  PlanMonitor m(o, trinity_planning_map());
  m.follow(kPath, 0);
  m.update({2.23, 2.23, 0}, nullptr, 1);
  CHECK_FALSE(m.update({1.07, 2.23, 3.14}, nullptr, 2).goal_reached);
  CHECK(m.update({1.03, 2.24, 3.14}, nullptr, 3).goal_reached);
}

TEST_CASE("plan monitor: an overlay obstacle on the plan ahead blocks it, one behind does not",
          "[functional]") {
  PlanMonitorOptions o;
  o.blocked_ahead = 0.5;
  o.blocked_persist_s = 0.5;
  PlanMonitor m(o, trinity_planning_map());
  m.follow(kPath, 0);
  auto overlay = std::make_shared<ObstacleOverlay>(trinity_planning_map()->grid());
  CHECK_FALSE(m.update({2.23, 1.30, 1.57}, overlay.get(), 1).blocked);
  overlay->add_box({2.20, 1.60}, {2.26, 1.66});
  CHECK_FALSE(m.update({2.23, 1.30, 1.57}, overlay.get(), 2).blocked);  // not for long enough
  CHECK(m.update({2.23, 1.30, 1.57}, overlay.get(), 2.5).blocked);
  // Farther ahead than blocked_ahead (and its inflation): not yet.
  ObstacleOverlay far(trinity_planning_map()->grid());
  far.add_box({2.20, 1.95}, {2.26, 2.01});
  CHECK_FALSE(m.update({2.23, 1.30, 1.57}, &far, 3).blocked);
  m.follow(kPath, 3);
  m.update({2.23, 2.23, 0}, nullptr, 4);
  CHECK_FALSE(m.update({2.00, 2.23, 3.14}, overlay.get(), 5).blocked);
}

TEST_CASE("plan monitor: no progress for stall_s is a stall, progress resets the clock",
          "[functional]") {
  PlanMonitorOptions o;
  o.stall_s = 5;
  o.progress_m = 0.03;
  PlanMonitor m(o, trinity_planning_map());
  m.follow(kPath, 0);
  CHECK_FALSE(m.update({2.23, 1.14, 1.57}, nullptr, 4).stalled);
  CHECK(m.update({2.23, 1.15, 1.57}, nullptr, 5.5).stalled);
  CHECK_FALSE(m.update({2.23, 1.30, 1.57}, nullptr, 6).stalled);
  CHECK(m.update({2.23, 1.31, 1.57}, nullptr, 11.5).stalled);
}
