#include "hycar/deliberative/path_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

using mrpt::math::TPoint2D;

bool segment_clear(const PlanningMap& map, const ObstacleOverlay* overlay, const TPoint2D& a,
                   const TPoint2D& b) {
  // Amanatides & Woo traversal in cell units; at an exact corner crossing both side cells are
  // tested, so the segment never slips between two blocked cells that touch diagonally.
  const maps::GridMap& g = map.grid();
  const double res = g.resolution();
  const double ax = (a.x - g.x_min()) / res, ay = (a.y - g.y_min()) / res;
  const double bx = (b.x - g.x_min()) / res, by = (b.y - g.y_min()) / res;
  int cx = static_cast<int>(std::floor(ax)), cy = static_cast<int>(std::floor(ay));
  const int ex = static_cast<int>(std::floor(bx)), ey = static_cast<int>(std::floor(by));
  const auto ok = [&](int x, int y) {
    return g.inside(x, y) && map.passable(g.index(x, y), overlay);
  };
  if (!ok(cx, cy))
    return false;
  const double dx = bx - ax, dy = by - ay;
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_x = dx != 0 ? std::abs(1.0 / dx) : inf;
  const double delta_y = dy != 0 ? std::abs(1.0 / dy) : inf;
  double t_x = dx != 0 ? (dx > 0 ? (cx + 1 - ax) : (ax - cx)) * delta_x : inf;
  double t_y = dy != 0 ? (dy > 0 ? (cy + 1 - ay) : (ay - cy)) * delta_y : inf;
  int guard = std::abs(ex - cx) + std::abs(ey - cy) + 2;
  while ((cx != ex || cy != ey) && guard-- > 0) {
    if (std::abs(t_x - t_y) < 1e-12) {
      if (!ok(cx + step_x, cy) || !ok(cx, cy + step_y))
        return false;
      cx += step_x;
      cy += step_y;
      t_x += delta_x;
      t_y += delta_y;
    } else if (t_x < t_y) {
      cx += step_x;
      t_x += delta_x;
    } else {
      cy += step_y;
      t_y += delta_y;
    }
    if (!ok(cx, cy))
      return false;
  }
  // A walk that rounding led past the end cell proves nothing: call the segment blocked.
  return cx == ex && cy == ey;
}

std::vector<TPoint2D> shortcut(const PlanningMap& map, const ObstacleOverlay* overlay,
                               const std::vector<TPoint2D>& points) {
  if (points.size() <= 2)
    return points;
  std::vector<TPoint2D> out{points.front()};
  std::size_t anchor = 0;
  // Greedy pulling: keep the last point still visible from the anchor. Visibility is tested
  // once per point, so the cost is the path length times the length of a leg.
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    if (!segment_clear(map, overlay, points[anchor], points[k + 1])) {
      out.push_back(points[k]);
      anchor = k;
    }
  }
  out.push_back(points.back());
  return out;
}

PathMeasures measure(const PlanningMap& map, const std::vector<TPoint2D>& w) {
  PathMeasures m;
  m.tightest_radius_m = std::numeric_limits<double>::infinity();
  if (w.empty())
    return m;
  const maps::GridMap& g = map.grid();
  const double step = g.resolution() / 2;
  double clearance = std::numeric_limits<double>::infinity();
  const auto sample = [&](const TPoint2D& p) {
    const std::int64_t c = map.cell_at(p);
    clearance = std::min(clearance, c < 0 ? 0.0 : static_cast<double>(map.wall_distance(c)));
  };
  sample(w.front());
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double len = std::hypot(w[i].x - w[i - 1].x, w[i].y - w[i - 1].y);
    m.length_m += len;
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      sample({w[i - 1].x + t * (w[i].x - w[i - 1].x), w[i - 1].y + t * (w[i].y - w[i - 1].y)});
    }
  }
  m.min_clearance_m = clearance;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const double a = std::hypot(w[i].x - w[i - 1].x, w[i].y - w[i - 1].y);
    const double b = std::hypot(w[i + 1].x - w[i].x, w[i + 1].y - w[i].y);
    if (a <= 0 || b <= 0)
      continue;
    const double h1 = std::atan2(w[i].y - w[i - 1].y, w[i].x - w[i - 1].x);
    const double h2 = std::atan2(w[i + 1].y - w[i].y, w[i + 1].x - w[i].x);
    const double turn = std::abs(std::remainder(h2 - h1, 2 * M_PI));
    m.sharpest_turn_deg = std::max(m.sharpest_turn_deg, turn * 180.0 / M_PI);
    if (turn > 1e-9)
      m.tightest_radius_m = std::min(m.tightest_radius_m, std::min(a, b) / 2 / std::tan(turn / 2));
  }
  return m;
}

}  // namespace hycar::deliberative
