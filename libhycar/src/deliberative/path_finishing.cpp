#include "hycar/deliberative/path_finishing.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>

#include "hycar/deliberative/path_geometry.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

using mrpt::math::TPoint2D;

void finish_path(const PlanningMap& map, const ObstacleOverlay* overlay, bool do_shortcut,
                 const TPoint2D& start, const TPoint2D& goal, std::vector<TPoint2D> inner,
                 Path& path) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<TPoint2D> points;
  points.reserve(inner.size() + 2);
  points.push_back(start);
  // Only the points where the cell path turns can be corners of the shortcut path worth
  // keeping; dropping the ones in between cuts the line-of-sight tests from one per cell to one
  // per turn (a long corridor run is one test, not hundreds).
  for (std::size_t i = 0; i < inner.size(); ++i) {
    if (i > 0 && i + 1 < inner.size()) {
      const double ax = inner[i].x - inner[i - 1].x, ay = inner[i].y - inner[i - 1].y;
      const double bx = inner[i + 1].x - inner[i].x, by = inner[i + 1].y - inner[i].y;
      if (std::abs(ax * by - ay * bx) < 1e-12 && ax * bx + ay * by > 0)
        continue;
    }
    points.push_back(inner[i]);
  }
  points.push_back(goal);
  path.waypoints = do_shortcut ? shortcut(map, overlay, points) : std::move(points);
  const PathMeasures m = measure(map, path.waypoints);
  path.length_m = m.length_m;
  path.min_clearance_m = m.min_clearance_m;
  path.sharpest_turn_deg = m.sharpest_turn_deg;
  path.tightest_radius_m = m.tightest_radius_m;
  path.time.smoothing = elapsed_ms(t0);
}

std::vector<int> regions_along(const PlanningMap& map, const std::vector<std::uint32_t>& cells) {
  std::vector<int> out;
  for (std::uint32_t c : cells) {
    const int r = map.region_of_cell(c);
    if (r >= 0 && (out.empty() || out.back() != r))
      out.push_back(r);
  }
  return out;
}

namespace {

std::string region_name(const PlanningMap& map, int r) {
  return std::to_string(r) + " '" + map.topology().regions()[static_cast<std::size_t>(r)].label +
         "'";
}

std::string point_text(const TPoint2D& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p.x, p.y);
  return buf;
}

}  // namespace

std::string no_path_reason(const PlanningMap& map, const ObstacleOverlay* overlay,
                           std::uint32_t start_cell, std::uint32_t goal_cell) {
  const maps::GridMap& g = map.grid();
  const int w = g.width(), h = g.height();
  std::vector<std::uint8_t> seen(g.cell_count(), 0);
  std::deque<std::uint32_t> queue{start_cell};
  seen[start_cell] = 1;
  const std::size_t regions = map.topology().regions().size();
  std::vector<std::uint8_t> reached(regions, 0);
  while (!queue.empty()) {
    const std::uint32_t c = queue.front();
    queue.pop_front();
    const int r = map.region_of_cell(c);
    if (r >= 0)
      reached[static_cast<std::size_t>(r)] = 1;
    const int cx = static_cast<int>(c % w), cy = static_cast<int>(c / w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= w || y >= h)
          continue;
        const auto n = static_cast<std::uint32_t>(y * w + x);
        if (seen[n] || !map.passable(n, overlay))
          continue;
        // The search's own rule: a diagonal step needs both side cells.
        if (dx != 0 && dy != 0 &&
            (!map.passable(static_cast<std::uint32_t>(cy * w + x), overlay) ||
             !map.passable(static_cast<std::uint32_t>(y * w + cx), overlay)))
          continue;
        seen[n] = 1;
        queue.push_back(n);
      }
    }
  }
  // Regions with passable cells none of which the start reaches.
  std::vector<std::uint8_t> has_passable(regions, 0);
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    const int r = map.region_of_cell(c);
    if (r >= 0 && map.passable(c, overlay))
      has_passable[static_cast<std::size_t>(r)] = 1;
  }
  std::string cut;
  int listed = 0, total = 0;
  for (std::size_t r = 0; r < regions; ++r) {
    if (!has_passable[r] || reached[r])
      continue;
    ++total;
    if (listed < 8) {
      cut += (listed ? ", " : "") + region_name(map, static_cast<int>(r));
      ++listed;
    }
  }
  if (total > listed)
    cut += " and " + std::to_string(total - listed) + " more";
  const int sr = map.region_of_cell(start_cell), gr = map.region_of_cell(goal_cell);
  std::string s =
      "no path from region " + region_name(map, sr) + " to region " + region_name(map, gr) + ": ";
  if (reached[static_cast<std::size_t>(gr)])
    return s + "the goal's part of its region is cut off from the start";
  return s + "cut off from the start: " + (cut.empty() ? "the goal's region" : "regions " + cut);
}

std::string endpoint_problem(const PlanningMap& map, const ObstacleOverlay* overlay,
                             const TPoint2D& start, const TPoint2D& goal) {
  for (const auto& [name, p] : {std::pair{"start", start}, std::pair{"goal", goal}}) {
    const std::int64_t c = map.cell_at(p);
    if (c < 0)
      return std::string(name) + " " + point_text(p) + " lies outside the grid";
    if (!map.passable(static_cast<std::size_t>(c), overlay))
      return std::string(name) + " " + point_text(p) +
             " is not free in configuration space (wall, robot radius or overlay)";
  }
  return {};
}

}  // namespace hycar::deliberative
