#pragma once

#include <mrpt/math/TPoint2D.h>

#include <cstdint>
#include <vector>

namespace hycar::maps {
class GridMap;
}

namespace hycar::deliberative {

// Obstacles the map does not know about (boxes seen by the sonars, people), as grid cells over
// the map's grid. The map itself stays untouched: the planners treat a cell as blocked when the
// grid's configuration space leaves it free but an overlay obstacle lies closer than the robot
// radius, with the same rule the grid's own inflation uses. The functional layer's map updater
// owns and fills it; planners read a const snapshot. Each change bumps version().
class ObstacleOverlay {
 public:
  explicit ObstacleOverlay(const maps::GridMap& grid);

  void add_cell(int cx, int cy);
  void remove_cell(int cx, int cy);
  // Every cell whose centre lies in the axis-aligned box or the disc (world coordinates, m).
  void add_box(const mrpt::math::TPoint2D& lo, const mrpt::math::TPoint2D& hi);
  void add_disc(const mrpt::math::TPoint2D& centre, double radius);
  void clear();

  bool is_obstacle(std::size_t cell) const { return obstacle_[cell] != 0; }
  // An obstacle cell lies within the robot radius of this cell's centre.
  bool blocks(std::size_t cell) const { return cover_[cell] != 0; }
  std::size_t obstacle_cell_count() const { return obstacle_count_; }
  std::uint64_t version() const { return version_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The grid's geometry: cell (cx, cy) is centred on x_min + (cx + 0.5) resolution, likewise y.
  double x_min() const { return x_min_; }
  double y_min() const { return y_min_; }
  double resolution() const { return resolution_; }

 private:
  void spread(int cx, int cy, int delta);

  int width_ = 0;
  int height_ = 0;
  double x_min_ = 0, y_min_ = 0, resolution_ = 0;
  // Cell offsets within the inflation radius, precomputed once for spread().
  std::vector<std::pair<int, int>> disc_;
  std::vector<std::uint8_t> obstacle_;
  // How many obstacle cells cover each cell: removing one obstacle uncovers exactly its disc.
  std::vector<std::uint16_t> cover_;
  std::size_t obstacle_count_ = 0;
  std::uint64_t version_ = 0;
};

}  // namespace hycar::deliberative
