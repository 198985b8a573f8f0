#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <memory>
#include <optional>
#include <vector>

namespace hycar::deliberative {
class ObstacleOverlay;
class PlanningMap;
}  // namespace hycar::deliberative

namespace hycar::functional {

struct PlanMonitorOptions {
  // The near target is this far ahead along the plan: far enough for a car-like robot to turn
  // into it smoothly, near enough that it does not cut the corners the plan goes round.
  double lookahead = 0.10;       // m
  double goal_tolerance = 0.05;  // m
  double blocked_ahead = 0.60;   // m of the plan ahead checked against the overlay
  // A blockage must last this long to count: the overlay grows cell by cell as an obstacle comes
  // into view (and its sonar arcs leave passing ghosts), and re-planning at each new cell would
  // churn plans faster than the robot can follow any. The cost: half a second more driving
  // towards a real blockage.
  double blocked_persist_s = 0.5;
  double stall_s = 10;       // no progress along the plan for this long is a stall
  double progress_m = 0.03;  // what counts as progress
};

// What the monitor says of the plan being followed, one cycle.
struct PlanReport {
  std::optional<mrpt::math::TPoint2D> target;  // the near target, none without a plan
  double remaining_m = 0;                      // along the plan, from the robot's projection
  int waypoint = 0;                            // index of the next plan vertex
  bool goal_reached = false;
  bool blocked = false;  // the overlay blocks the plan ahead
  bool stalled = false;
};

// The functional layer's plan monitor (paper §2.1.4): projects the estimate onto the plan,
// advances along it (never back), hands the vital layer the near target, and says when the goal
// is reached, when the overlay blocks the way ahead and when progress has stopped.
class PlanMonitor {
 public:
  PlanMonitor(const PlanMonitorOptions& options,
              std::shared_ptr<const deliberative::PlanningMap> map);

  // A new plan replaces the old one; `time` starts its stall clock.
  void follow(std::vector<mrpt::math::TPoint2D> waypoints, double time);
  void clear() { waypoints_.clear(); }
  bool following() const { return waypoints_.size() >= 2; }

  PlanReport update(const mrpt::math::TPose2D& pose, const deliberative::ObstacleOverlay* overlay,
                    double time);

 private:
  void project(const mrpt::math::TPoint2D& p);
  mrpt::math::TPoint2D point_ahead(double distance) const;
  double remaining() const;
  bool blocked_ahead(const deliberative::ObstacleOverlay& overlay) const;

  PlanMonitorOptions options_;
  std::shared_ptr<const deliberative::PlanningMap> map_;
  std::vector<mrpt::math::TPoint2D> waypoints_;
  std::size_t segment_ = 0;  // the robot projects onto waypoints_[segment_ .. segment_ + 1]
  double along_ = 0;         // m from waypoints_[segment_]
  double best_remaining_ = 0;
  double progress_at_ = 0;     // when best_remaining_ last improved
  double blocked_since_ = -1;  // when the overlay began to block the plan ahead; -1: it does not
};

}  // namespace hycar::functional
