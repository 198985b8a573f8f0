#include "hycar/maps/grid_map.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "hycar/core/input_error.h"
#include "hycar/maps/polygon_map.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using Ring = std::vector<TPoint2D>;

// Far below what the cell-centre rule resolves, yet cheap: fillPoly keeps vertices to 1/256 cell.
constexpr int kMaxShift = 8;
// fillPoly takes fixed-point vertices as int; keep their magnitude clear of its range.
constexpr double kMaxFixed = static_cast<double>(1 << 30);

struct Extent {
  double x_min = 0;
  double y_min = 0;
  double width = 0;  // in cells; double so that absurd extents are caught before any int overflows
  double height = 0;
};

InputError grid_error(const std::string& key, const std::string& problem) {
  return InputError({.section = "grid", .key = key}, problem);
}

void check_options(const GridOptions& o) {
  if (!(o.resolution > 0) || !std::isfinite(o.resolution)) {
    throw grid_error("resolution", "must be a finite number > 0");
  }
  if (!(o.margin >= 0) || !std::isfinite(o.margin)) {
    throw grid_error("margin", "must be a finite number >= 0");
  }
  if (!(o.robot_radius >= 0) || !std::isfinite(o.robot_radius)) {
    throw grid_error("robot_radius", "must be a finite number >= 0");
  }
  if (o.max_memory_mib <= 0)
    throw grid_error("max_memory_mib", "must be > 0");
}

// The lower corner snaps to a whole number of cells from the world origin because MRPT's
// setSize does the same: without it the MRPT copy (and every .gridmap.gz) would sit up to half a
// cell away from this grid.
Extent extent_of(const TPoint2D& lo, const TPoint2D& hi, const GridOptions& o) {
  const double res = o.resolution;
  // Tolerances absorb the rounding of corners that lie on a cell boundary, so such a corner does
  // not cost a whole extra row of margin.
  constexpr double eps = 1e-9;
  Extent e;
  e.x_min = std::floor((lo.x - o.margin) / res + eps) * res;
  e.y_min = std::floor((lo.y - o.margin) / res + eps) * res;
  e.width = std::max(1.0, std::ceil((hi.x + o.margin - e.x_min) / res - eps));
  e.height = std::max(1.0, std::ceil((hi.y + o.margin - e.y_min) / res - eps));
  if (!std::isfinite(e.x_min) || !std::isfinite(e.y_min) || !std::isfinite(e.width) ||
      !std::isfinite(e.height)) {
    throw InputError({.section = "grid"}, "the polygon map has no finite extent to rasterise");
  }
  return e;
}

// Runs before any allocation, so that a mistyped resolution fails at once instead of swapping the
// machine to a halt.
void check_size(const Extent& e, const GridOptions& o) {
  std::ostringstream grid;
  grid << "the grid would be " << std::fixed << std::setprecision(0) << e.width << "x" << e.height
       << " cells at " << std::defaultfloat << std::setprecision(6) << o.resolution << " m";
  // Two cells of padding for the distance transform must fit in an int as well.
  constexpr double max_side = static_cast<double>(INT_MAX) - 2;
  if (e.width > max_side || e.height > max_side) {
    grid << ", more than the " << INT_MAX << " cells a side can have; use a coarser resolution";
    throw grid_error("resolution", grid.str());
  }
  const double needed = e.width * e.height * static_cast<double>(GridMap::bytes_per_cell());
  const double mib = 1024.0 * 1024.0;
  if (needed > o.max_memory_mib * mib) {
    grid << " and need " << std::fixed << std::setprecision(0) << std::ceil(needed / mib)
         << " MiB (" << GridMap::bytes_per_cell() << " bytes per cell), more than the "
         << o.max_memory_mib << " MiB cap; use a coarser resolution or raise max_memory_mib";
    throw grid_error("max_memory_mib", grid.str());
  }
}

// Coordinates in which OpenCV's drawing functions put the centre of cell (cx, cy) at (cx, cy).
std::vector<Ring> pixel_rings(const PolygonMap& map, double x_min, double y_min, double res) {
  std::vector<Ring> rings;
  auto add = [&](const Ring& ring) {
    if (ring.size() < 3)
      return;
    Ring& out = rings.emplace_back();
    out.reserve(ring.size());
    for (const auto& p : ring)
      out.push_back({(p.x - x_min) / res - 0.5, (p.y - y_min) / res - 0.5});
  };
  for (const auto& poly : map.free_space()) {
    add(poly.outer);
    for (const auto& h : poly.holes)
      add(h);
  }
  return rings;
}

// Exact even-odd membership of cell centres, from where the ring edges cross each row's centre
// line. It is needed because fillPoly alone cannot give the cell-centre rule: it always draws
// the outline into the fill and snaps vertices to pixel rows, which adds about half a cell of
// free space along every edge (1.6 to 2 % of the area of the test maps at 1 cm).
class CentreTest {
 public:
  CentreTest(const std::vector<Ring>& rings, int height) : crossings_(height) {
    for (const Ring& ring : rings) {
      for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        add_edge(ring[j], ring[i]);
      }
    }
    for (auto& row : crossings_)
      std::sort(row.begin(), row.end());
  }

  bool is_free(int cx, int cy) const {
    const auto& row = crossings_[cy];
    const auto right = row.end() - std::upper_bound(row.begin(), row.end(), double(cx));
    return right % 2 == 1;
  }

 private:
  // Half-open in y (a crossing counts when exactly one end lies at or below the row), so a
  // vertex on a row's centre line is counted once, as in the usual crossing-number test.
  void add_edge(const TPoint2D& a, const TPoint2D& b) {
    if (a.y == b.y)
      return;
    const int rows = static_cast<int>(crossings_.size());
    const int from = std::max(0, static_cast<int>(std::ceil(std::min(a.y, b.y))));
    const int to = std::min(rows - 1, static_cast<int>(std::ceil(std::max(a.y, b.y))) - 1);
    for (int cy = from; cy <= to; ++cy) {
      if ((a.y <= cy) == (b.y <= cy))
        continue;
      crossings_[cy].push_back(a.x + (cy - a.y) * (b.x - a.x) / (b.y - a.y));
    }
  }

  std::vector<std::vector<double>> crossings_;
};

// Fills `mask` (1 = free) with every cell whose centre lies in free space: fillPoly does the
// bulk at fixed-point precision, outer rings and holes in one call so that holes stay empty; the
// cells along the outline, where its convention differs from the centre rule, are then decided
// exactly.
void rasterise_free(const std::vector<Ring>& rings, cv::Mat& mask) {
  if (rings.empty())
    return;
  int shift = kMaxShift;
  const double side = std::max(mask.cols, mask.rows) + 2.0;
  while (shift > 0 && side * (1 << shift) >= kMaxFixed)
    --shift;
  const double scale = 1 << shift;

  std::vector<std::vector<cv::Point>> fixed;
  fixed.reserve(rings.size());
  for (const Ring& ring : rings) {
    auto& out = fixed.emplace_back();
    out.reserve(ring.size());
    for (const auto& p : ring) {
      out.emplace_back(static_cast<int>(std::lround(p.x * scale)),
                       static_cast<int>(std::lround(p.y * scale)));
    }
  }
  cv::fillPoly(mask, fixed, cv::Scalar(1), cv::LINE_8, shift);

  const CentreTest centre(rings, mask.rows);
  // fillPoly's outline pixels and their neighbours: its fill strays at most one cell from the
  // outline it draws, so this band holds every cell where it can differ from the centre rule
  // (checked cell by cell against point-in-polygon on thousands of random polygons).
  for (const Ring& ring : rings) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const cv::Point a(static_cast<int>(std::lround(ring[j].x)),
                        static_cast<int>(std::lround(ring[j].y)));
      const cv::Point b(static_cast<int>(std::lround(ring[i].x)),
                        static_cast<int>(std::lround(ring[i].y)));
      cv::LineIterator it(mask, a, b, 8);
      for (int n = 0; n < it.count; ++n, ++it) {
        const cv::Point p = it.pos();
        for (int cy = std::max(0, p.y - 1); cy <= std::min(mask.rows - 1, p.y + 1); ++cy) {
          auto* row = mask.ptr<std::uint8_t>(cy);
          for (int cx = std::max(0, p.x - 1); cx <= std::min(mask.cols - 1, p.x + 1); ++cx) {
            row[cx] = centre.is_free(cx, cy) ? 1 : 0;
          }
        }
      }
    }
  }
}

// Free cells whose centre is at least `radius_cells` from the obstacle boundary.
std::vector<std::uint8_t> inflate(const cv::Mat& free, double radius_cells) {
  // A border of occupied cells, so that the edge of the grid bounds free space even with no
  // margin (distanceTransform does not treat the outside of the image as an obstacle).
  cv::Mat padded;
  cv::copyMakeBorder(free, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat distance;
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  padded.release();
  // The transform measures centre to centre; the boundary lies about half a cell before the
  // nearest occupied centre.
  const double threshold = radius_cells + 0.5;
  std::vector<std::uint8_t> out(free.total(), 0);
  for (int cy = 0; cy < free.rows; ++cy) {
    const float* d = distance.ptr<float>(cy + 1) + 1;
    std::uint8_t* o = out.data() + static_cast<std::size_t>(cy) * free.cols;
    for (int cx = 0; cx < free.cols; ++cx)
      o[cx] = d[cx] >= threshold ? 1 : 0;
  }
  return out;
}

int to_cell(double v) {
  const double c = std::floor(v);
  if (!(c >= INT_MIN))
    return INT_MIN;  // also NaN: never inside
  if (c > INT_MAX)
    return INT_MAX;
  return static_cast<int>(c);
}

}  // namespace

void GridMap::check_extent(const TPoint2D& lo, const TPoint2D& hi, const GridOptions& options) {
  check_options(options);
  check_size(extent_of(lo, hi, options), options);
}

GridMap GridMap::rasterize(const PolygonMap& map, const GridOptions& options) {
  check_options(options);
  const Extent e = extent_of(map.min_corner(), map.max_corner(), options);
  check_size(e, options);

  GridMap grid;
  grid.width_ = static_cast<int>(e.width);
  grid.height_ = static_cast<int>(e.height);
  grid.resolution_ = options.resolution;
  grid.x_min_ = e.x_min;
  grid.y_min_ = e.y_min;
  grid.robot_radius_ = options.robot_radius;
  grid.free_.assign(grid.cell_count(), 0);

  // A header over free_ itself: OpenCV draws straight into the layer, no copy.
  cv::Mat mask(grid.height_, grid.width_, CV_8U, grid.free_.data());
  rasterise_free(pixel_rings(map, grid.x_min_, grid.y_min_, grid.resolution_), mask);
  grid.cspace_free_ = options.robot_radius > 0
                          ? inflate(mask, options.robot_radius / options.resolution)
                          : grid.free_;
  return grid;
}

std::size_t GridMap::free_cell_count() const {
  return static_cast<std::size_t>(
      std::count_if(free_.begin(), free_.end(), [](std::uint8_t c) { return c != 0; }));
}

int GridMap::cell_x(double x) const {
  return to_cell((x - x_min_) / resolution_);
}

int GridMap::cell_y(double y) const {
  return to_cell((y - y_min_) / resolution_);
}

mrpt::math::TPoint2D GridMap::cell_center(int cx, int cy) const {
  return {x_min_ + (cx + 0.5) * resolution_, y_min_ + (cy + 0.5) * resolution_};
}

mrpt::maps::COccupancyGridMap2D GridMap::to_mrpt(bool cspace) const {
  using mrpt::maps::COccupancyGridMap2D;
  COccupancyGridMap2D grid;
  grid.setSize(static_cast<float>(x_min_), static_cast<float>(x_min_ + width_ * resolution_),
               static_cast<float>(y_min_), static_cast<float>(y_min_ + height_ * resolution_),
               static_cast<float>(resolution_), 1.0f);
  if (grid.getSizeX() != static_cast<unsigned>(width_) ||
      grid.getSizeY() != static_cast<unsigned>(height_)) {
    throw std::logic_error("MRPT sized the occupancy grid " + std::to_string(grid.getSizeX()) +
                           "x" + std::to_string(grid.getSizeY()) + " instead of " +
                           std::to_string(width_) + "x" + std::to_string(height_));
  }
  // MRPT's cell value is the probability of being free: 1 free, 0 occupied.
  const auto free_value = COccupancyGridMap2D::p2l(1.0f);
  const auto occupied_value = COccupancyGridMap2D::p2l(0.0f);
  const std::vector<std::uint8_t>& layer = cspace ? cspace_free_ : free_;
  for (int cy = 0; cy < height_; ++cy) {
    auto* row = grid.getRow(cy);
    const std::uint8_t* src = layer.data() + index(0, cy);
    for (int cx = 0; cx < width_; ++cx)
      row[cx] = src[cx] ? free_value : occupied_value;
  }
  return grid;
}

GridMap GridMap::from_mrpt(const mrpt::maps::COccupancyGridMap2D& grid, double robot_radius) {
  if (!(robot_radius >= 0) || !std::isfinite(robot_radius))
    throw grid_error("robot_radius", "must be a finite number >= 0");
  GridMap out;
  out.width_ = static_cast<int>(grid.getSizeX());
  out.height_ = static_cast<int>(grid.getSizeY());
  out.resolution_ = grid.getResolution();
  out.x_min_ = grid.getXMin();
  out.y_min_ = grid.getYMin();
  out.robot_radius_ = robot_radius;
  out.free_.assign(out.cell_count(), 0);
  for (int cy = 0; cy < out.height_; ++cy) {
    std::uint8_t* dst = out.free_.data() + out.index(0, cy);
    for (int cx = 0; cx < out.width_; ++cx)
      dst[cx] = grid.getCell(cx, cy) > 0.5f ? 1 : 0;
  }
  if (robot_radius > 0) {
    const cv::Mat mask(out.height_, out.width_, CV_8U, out.free_.data());
    out.cspace_free_ = inflate(mask, robot_radius / out.resolution_);
  } else {
    out.cspace_free_ = out.free_;
  }
  return out;
}

std::size_t GridMap::bytes_per_cell() {
  // Everything a grid cell costs over a scenario's life, so the cap bounds real memory use.
  constexpr std::size_t free_layer = 1;
  constexpr std::size_t cspace_layer = 1;
  constexpr std::size_t region_labels = 4;  // the topology's int32 region id per cell
  // The int32 image the topology fills its regions' polygons into, alive with the ids: without
  // it a 252 MiB grid (fuzz_dxf's 248 x 8 m drawing at 1 cm) peaked at 336 MB.
  constexpr std::size_t region_fill = 4;
  constexpr std::size_t mrpt_copy = sizeof(mrpt::maps::COccupancyGridMap2D::cellType);
  constexpr std::size_t export_image = 1;   // the 8-bit image a PNG/PGM export builds
  constexpr std::size_t inflation = 1 + 4;  // padded mask + float distances while inflating
  return free_layer + cspace_layer + region_labels + region_fill + mrpt_copy + export_image +
         inflation;
}

}  // namespace hycar::maps
