#include "hycar/localizer/distance_field.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hycar/maps/grid_map.h"

namespace hycar::localizer {

DistanceField::DistanceField(const maps::GridMap& grid)
    : width_(grid.width() + 2), height_(grid.height() + 2) {
  free_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0);
  clearance_.assign(free_.size(), 0.0f);
  const cv::Mat mask(grid.height(), grid.width(), CV_8U,
                     const_cast<std::uint8_t*>(grid.free_cells().data()));
  // Headers over the members: OpenCV writes the padded layers in place.
  cv::Mat padded(height_, width_, CV_8U, free_.data());
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat clearance(height_, width_, CV_32F, clearance_.data());
  cv::distanceTransform(padded, clearance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
}

double DistanceField::march(double ox, double oy, double dx, double dy, double limit) const {
  // No point of a cell lies farther than half a diagonal from its centre, so no occupied cell is
  // nearer to a point than the centres' distance less a diagonal.
  constexpr double kDiagonal = std::numbers::sqrt2;
  // Divided once per ray, not at every cell boundary: table builds cast millions of rays.
  const double inv_dx = 1.0 / dx, inv_dy = 1.0 / dy;
  double t = 0;
  while (t < limit) {
    const double px = ox + t * dx;
    const double py = oy + t * dy;
    const int ix = static_cast<int>(std::floor(px));
    const int iy = static_cast<int>(std::floor(py));
    const std::size_t cell = index(ix, iy);
    if (free_[cell] == 0)
      return t;
    const double safe = clearance_[cell] - kDiagonal;
    if (safe >= 1) {
      t += safe;
      continue;
    }
    const double tx = dx > 0   ? (ix + 1 - px) * inv_dx
                      : dx < 0 ? (ix - px) * inv_dx
                               : std::numeric_limits<double>::infinity();
    const double ty = dy > 0   ? (iy + 1 - py) * inv_dy
                      : dy < 0 ? (iy - py) * inv_dy
                               : std::numeric_limits<double>::infinity();
    // The nudge puts the point inside the next cell rather than on its boundary.
    t += std::min(tx, ty) + 1e-9;
  }
  return limit;
}

std::size_t DistanceField::bytes() const {
  return free_.size() * sizeof(std::uint8_t) + clearance_.size() * sizeof(float);
}

}  // namespace hycar::localizer
