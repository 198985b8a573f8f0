#include "figure_canvas.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "hycar/maps/grid_map.h"
#include "simrob3d/world.h"

namespace simrob3d {
using mrpt::math::TPoint2D;

namespace {

cv::Scalar colour_of(const FigureLayer& l) {
  return cv::Scalar(l.bgr[0], l.bgr[1], l.bgr[2]);
}

}  // namespace

FigureCanvas::FigureCanvas(const hycar::maps::GridMap& g)
    : x_min_(g.x_min()),
      y_min_(g.y_min()),
      resolution_(g.resolution()),
      scale_(std::max(1.0, 900.0 / std::max(g.width(), g.height()))) {
  const int w = static_cast<int>(g.width() * scale_), h = static_cast<int>(g.height() * scale_);
  cv::Mat small(g.height(), g.width(), CV_8UC3);
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      small.at<cv::Vec3b>(g.height() - 1 - cy, cx) =
          g.is_free(cx, cy) ? cv::Vec3b(255, 255, 255) : cv::Vec3b(90, 90, 90);
    }
  }
  cv::resize(small, background_, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
}

cv::Point FigureCanvas::px(const TPoint2D& p) const {
  return cv::Point(
      static_cast<int>(std::lround((p.x - x_min_) / resolution_ * scale_)),
      static_cast<int>(std::lround(background_.rows - (p.y - y_min_) / resolution_ * scale_)));
}

double FigureCanvas::pixels_per_metre() const {
  return scale_ / resolution_;
}

void FigureCanvas::draw_cells(cv::Mat& img, const std::vector<FigureLayer>& layers) const {
  for (const FigureLayer& layer : layers) {
    const double half = layer.cell_size / 2;
    for (const auto& c : layer.cells) {
      cv::rectangle(img, px({c.x - half, c.y - half}), px({c.x + half, c.y + half}),
                    colour_of(layer), cv::FILLED);
    }
  }
}

void FigureCanvas::draw_walls(cv::Mat& img, const World& world) const {
  for (const auto& ring : world.walls())
    draw_polyline(img, ring, true, cv::Scalar(40, 40, 200), 1);
}

void FigureCanvas::draw_lines(cv::Mat& img, const std::vector<FigureLayer>& layers) const {
  for (const FigureLayer& layer : layers) {
    for (const auto& line : layer.lines)
      draw_polyline(img, line, false, colour_of(layer), 1);
    for (const auto& p : layer.markers)
      cv::drawMarker(img, px(p), colour_of(layer), cv::MARKER_CROSS, 14, 2);
  }
}

void FigureCanvas::draw_polyline(cv::Mat& img, const std::vector<TPoint2D>& points, bool closed,
                                 const cv::Scalar& colour, int thickness) const {
  std::vector<cv::Point> pts;
  pts.reserve(points.size());
  for (const auto& p : points)
    pts.push_back(px(p));
  cv::polylines(img, pts, closed, colour, thickness, cv::LINE_AA);
}

}  // namespace simrob3d
