#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hycar/maps/grid_options.h"

namespace hycar::maps {

class PolygonMap;

// The grid view of the environment: free/occupied cells rasterised from the polygon map, plus
// an optional configuration-space layer (free cells at least robot_radius from any obstacle).
// Cell (cx, cy) covers x in [x_min + cx*res, x_min + (cx+1)*res), likewise y; cy grows with y,
// as in MRPT. Read-only once built, apart from a dynamic overlay a later module owns.
class GridMap {
 public:
  // Throws InputError when the grid would exceed options.max_memory_mib.
  static GridMap rasterize(const PolygonMap& map, const GridOptions& options);
  // Throws the InputError rasterize would for a map spanning at least lo..hi: a blueprint whose
  // walls alone make the grid too large is refused before its free space is computed, which
  // took seconds (fuzz_dxf: a 100 km drawing, 2.7 s) for a refusal that is certain.
  static void check_extent(const mrpt::math::TPoint2D& lo, const mrpt::math::TPoint2D& hi,
                           const GridOptions& options);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  double x_min() const { return x_min_; }
  double y_min() const { return y_min_; }
  double robot_radius() const { return robot_radius_; }
  std::size_t cell_count() const { return static_cast<std::size_t>(width_) * height_; }
  std::size_t free_cell_count() const;

  bool is_free(int cx, int cy) const { return free_[index(cx, cy)] != 0; }
  // Free in configuration space; equals is_free when robot_radius is 0.
  bool is_cspace_free(int cx, int cy) const { return cspace_free_[index(cx, cy)] != 0; }
  const std::vector<std::uint8_t>& free_cells() const { return free_; }
  const std::vector<std::uint8_t>& cspace_free_cells() const { return cspace_free_; }

  int cell_x(double x) const;
  int cell_y(double y) const;
  mrpt::math::TPoint2D cell_center(int cx, int cy) const;
  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  std::size_t index(int cx, int cy) const {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) + cx;
  }

  // MRPT's occupancy grid with the same geometry: free cells hold 1 and the others 0, as MRPT
  // counts them (its cell value is the probability of being free).
  mrpt::maps::COccupancyGridMap2D to_mrpt(bool cspace = false) const;
  // The reverse, for maps MRPT built (.gridmap files, grids made from a .simplemap): a cell is
  // free when MRPT deems it more likely free than not, so never-observed cells (0.5) are not
  // free. The configuration space is inflated by robot_radius as in rasterize.
  static GridMap from_mrpt(const mrpt::maps::COccupancyGridMap2D& grid, double robot_radius = 0);

  // Bytes a grid of this many cells needs across all its layers and exports.
  static std::size_t bytes_per_cell();

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0;
  double x_min_ = 0;
  double y_min_ = 0;
  double robot_radius_ = 0;
  std::vector<std::uint8_t> free_;
  std::vector<std::uint8_t> cspace_free_;
};

}  // namespace hycar::maps
