#include "hycar/deliberative/obstacle_overlay.h"

#include <algorithm>
#include <cmath>

#include "hycar/maps/grid_map.h"

namespace hycar::deliberative {

ObstacleOverlay::ObstacleOverlay(const maps::GridMap& grid)
    : width_(grid.width()),
      height_(grid.height()),
      x_min_(grid.x_min()),
      y_min_(grid.y_min()),
      resolution_(grid.resolution()),
      obstacle_(grid.cell_count(), 0),
      cover_(grid.cell_count(), 0) {
  // GridMap's inflation keeps a cell free when the distance from its centre to the nearest
  // occupied centre is at least radius + half a cell; anything nearer is covered.
  const double reach = grid.robot_radius() / grid.resolution() + 0.5;
  const int r = static_cast<int>(std::ceil(reach));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (std::hypot(dx, dy) < reach)
        disc_.emplace_back(dx, dy);
    }
  }
}

void ObstacleOverlay::spread(int cx, int cy, int delta) {
  for (const auto& [dx, dy] : disc_) {
    const int x = cx + dx, y = cy + dy;
    if (x < 0 || y < 0 || x >= width_ || y >= height_)
      continue;
    auto& c = cover_[static_cast<std::size_t>(y) * width_ + x];
    c = static_cast<std::uint16_t>(c + delta);
  }
}

void ObstacleOverlay::add_cell(int cx, int cy) {
  if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_)
    return;
  auto& o = obstacle_[static_cast<std::size_t>(cy) * width_ + cx];
  if (o)
    return;
  o = 1;
  ++obstacle_count_;
  spread(cx, cy, +1);
  ++version_;
}

void ObstacleOverlay::remove_cell(int cx, int cy) {
  if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_)
    return;
  auto& o = obstacle_[static_cast<std::size_t>(cy) * width_ + cx];
  if (!o)
    return;
  o = 0;
  --obstacle_count_;
  spread(cx, cy, -1);
  ++version_;
}

void ObstacleOverlay::add_box(const mrpt::math::TPoint2D& lo, const mrpt::math::TPoint2D& hi) {
  // Cells whose centre x_min + (c + 0.5) res lies in [lo, hi].
  const auto first = [&](double v, double origin) {
    return static_cast<int>(std::ceil((v - origin) / resolution_ - 0.5));
  };
  const auto last = [&](double v, double origin) {
    return static_cast<int>(std::floor((v - origin) / resolution_ - 0.5));
  };
  const int x0 = std::max(0, first(std::min(lo.x, hi.x), x_min_));
  const int x1 = std::min(width_ - 1, last(std::max(lo.x, hi.x), x_min_));
  const int y0 = std::max(0, first(std::min(lo.y, hi.y), y_min_));
  const int y1 = std::min(height_ - 1, last(std::max(lo.y, hi.y), y_min_));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx)
      add_cell(cx, cy);
  }
}

void ObstacleOverlay::add_disc(const mrpt::math::TPoint2D& centre, double radius) {
  const int x0 =
      std::max(0, static_cast<int>(std::floor((centre.x - radius - x_min_) / resolution_)));
  const int x1 = std::min(width_ - 1,
                          static_cast<int>(std::floor((centre.x + radius - x_min_) / resolution_)));
  const int y0 =
      std::max(0, static_cast<int>(std::floor((centre.y - radius - y_min_) / resolution_)));
  const int y1 = std::min(height_ - 1,
                          static_cast<int>(std::floor((centre.y + radius - y_min_) / resolution_)));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const double x = x_min_ + (cx + 0.5) * resolution_, y = y_min_ + (cy + 0.5) * resolution_;
      if (std::hypot(x - centre.x, y - centre.y) <= radius)
        add_cell(cx, cy);
    }
  }
}

void ObstacleOverlay::clear() {
  if (obstacle_count_ == 0)
    return;
  std::fill(obstacle_.begin(), obstacle_.end(), 0);
  std::fill(cover_.begin(), cover_.end(), 0);
  obstacle_count_ = 0;
  ++version_;
}

}  // namespace hycar::deliberative
