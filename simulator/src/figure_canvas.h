#pragma once

#include <mrpt/math/TPoint2D.h>
#include <opencv2/core.hpp>

#include <vector>

#include "simrob3d/cycle_observer.h"

namespace hycar::maps {
class GridMap;
}

namespace simrob3d {

class World;

// The picture of the map that the run's figure and its video frames share: the grid's cells
// (free white, occupied grey) scaled so that its longer side is about 900 px, the mapping from
// world coordinates to its pixels, and how the observers' layers and the world's walls are drawn
// on it.
class FigureCanvas {
 public:
  explicit FigureCanvas(const hycar::maps::GridMap& grid);

  const cv::Mat& background() const { return background_; }
  cv::Point px(const mrpt::math::TPoint2D& p) const;
  double pixels_per_metre() const;

  // The layers' filled cells, to go under every line.
  void draw_cells(cv::Mat& img, const std::vector<FigureLayer>& layers) const;
  // The world as it really is (it may differ from the map): its walls in red.
  void draw_walls(cv::Mat& img, const World& world) const;
  // The layers' lines and markers.
  void draw_lines(cv::Mat& img, const std::vector<FigureLayer>& layers) const;
  void draw_polyline(cv::Mat& img, const std::vector<mrpt::math::TPoint2D>& points, bool closed,
                     const cv::Scalar& colour, int thickness) const;

 private:
  double x_min_, y_min_, resolution_, scale_;
  cv::Mat background_;
};

}  // namespace simrob3d
