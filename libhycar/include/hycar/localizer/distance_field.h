#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hycar::maps {
class GridMap;
}

namespace hycar::localizer {

// A grid's free cells, padded by one occupied cell all round so that every ray ends inside,
// with the Euclidean distance from each cell centre to the nearest occupied one (OpenCV's
// distance transform): what the expected-range oracles march their rays over. Coordinates are
// padded cells: cell (i, j) spans [i, i+1) x [j, j+1), and grid cell (cx, cy) is (cx+1, cy+1).
class DistanceField {
 public:
  explicit DistanceField(const maps::GridMap& grid);

  // Distance in cells from (ox, oy) along the unit vector (dx, dy) to the first occupied cell,
  // or `limit`. Sphere tracing where the distance transform allows a step of at least a cell;
  // exact cell-by-cell traversal near obstacles, so a hit is found at the very cell boundary
  // the ray crosses.
  double march(double ox, double oy, double dx, double dy, double limit) const;

  bool is_free(int ix, int iy) const { return free_[index(ix, iy)] != 0; }
  // Cell centre to the nearest occupied cell centre, in cells.
  float clearance(int ix, int iy) const { return clearance_[index(ix, iy)]; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t bytes() const;

 private:
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(ix);
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> free_;
  std::vector<float> clearance_;
};

}  // namespace hycar::localizer
