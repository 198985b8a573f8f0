#include "hycar/functional/plan_monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hycar/deliberative/obstacle_overlay.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::functional {

using mrpt::math::TPoint2D;

namespace {

double distance(const TPoint2D& a, const TPoint2D& b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

// Distance along segment a-b of the point of it nearest p, and that nearest distance.
std::pair<double, double> project_on(const TPoint2D& a, const TPoint2D& b, const TPoint2D& p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  const TPoint2D q{a.x + t * dx, a.y + t * dy};
  return {t * std::sqrt(len2), distance(q, p)};
}

}  // namespace

PlanMonitor::PlanMonitor(const PlanMonitorOptions& options,
                         std::shared_ptr<const deliberative::PlanningMap> map)
    : options_(options), map_(std::move(map)) {}

void PlanMonitor::follow(std::vector<TPoint2D> waypoints, double time) {
  waypoints_ = std::move(waypoints);
  segment_ = 0;
  along_ = 0;
  best_remaining_ = remaining();
  progress_at_ = time;
  blocked_since_ = -1;
}

void PlanMonitor::project(const TPoint2D& p) {
  // Forward only, and over a few segments: a plan that passes near itself (a corridor walked
  // both ways) must not make the robot jump ahead to the return leg.
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_segment = segment_;
  double best_along = along_;
  const std::size_t last = std::min(waypoints_.size() - 1, segment_ + 4);
  for (std::size_t s = segment_; s < last; ++s) {
    auto [along, d] = project_on(waypoints_[s], waypoints_[s + 1], p);
    if (s == segment_ && along < along_) {
      // Behind where it already was on this segment (the estimate jitters back): it stays
      // there, and is as far from the plan as from that point. Skipping the segment instead
      // would send it on to the next one, however far ahead that begins.
      along = along_;
      d = distance(point_ahead(0), p);
    }
    if (d < best) {
      best = d;
      best_segment = s;
      best_along = along;
    }
  }
  segment_ = best_segment;
  along_ = best_along;
}

TPoint2D PlanMonitor::point_ahead(double ahead) const {
  double left = along_ + ahead;
  for (std::size_t s = segment_; s + 1 < waypoints_.size(); ++s) {
    const double len = distance(waypoints_[s], waypoints_[s + 1]);
    if (left <= len && len > 0) {
      const double t = left / len;
      return {waypoints_[s].x + t * (waypoints_[s + 1].x - waypoints_[s].x),
              waypoints_[s].y + t * (waypoints_[s + 1].y - waypoints_[s].y)};
    }
    left -= len;
  }
  return waypoints_.back();
}

double PlanMonitor::remaining() const {
  if (waypoints_.size() < 2)
    return 0;
  double sum = -along_;
  for (std::size_t s = segment_; s + 1 < waypoints_.size(); ++s)
    sum += distance(waypoints_[s], waypoints_[s + 1]);
  return std::max(0.0, sum);
}

bool PlanMonitor::blocked_ahead(const deliberative::ObstacleOverlay& overlay) const {
  // Sampled every half cell along the plan: no blocked cell can fall between two samples.
  const double step = map_->grid().resolution() / 2;
  for (double d = 0; d <= options_.blocked_ahead; d += step) {
    const std::int64_t cell = map_->cell_at(point_ahead(d));
    if (cell >= 0 && overlay.blocks(static_cast<std::size_t>(cell)))
      return true;
  }
  return false;
}

PlanReport PlanMonitor::update(const mrpt::math::TPose2D& pose,
                               const deliberative::ObstacleOverlay* overlay, double time) {
  PlanReport r;
  if (!following())
    return r;
  const TPoint2D p{pose.x, pose.y};
  project(p);
  r.remaining_m = remaining();
  r.waypoint = static_cast<int>(segment_ + 1);
  r.goal_reached = distance(p, waypoints_.back()) <= options_.goal_tolerance;
  r.target = point_ahead(options_.lookahead);
  if (overlay != nullptr && blocked_ahead(*overlay)) {
    if (blocked_since_ < 0)
      blocked_since_ = time;
    r.blocked = time - blocked_since_ >= options_.blocked_persist_s;
  } else {
    blocked_since_ = -1;
  }
  if (r.remaining_m < best_remaining_ - options_.progress_m) {
    best_remaining_ = r.remaining_m;
    progress_at_ = time;
  }
  r.stalled = time - progress_at_ > options_.stall_s;
  return r;
}

}  // namespace hycar::functional
