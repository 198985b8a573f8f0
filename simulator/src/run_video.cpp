#include "run_video.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hycar/core/input_error.h"
#include "hycar/maps/grid_map.h"
#include "simrob3d/scenario.h"
#include "simrob3d/world.h"

namespace simrob3d {
namespace fs = std::filesystem;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace {

constexpr double kFont = 0.45;
constexpr int kLine = 18, kMargin = 8;
// The caption band's lines: the simulator's, then the observers' (any beyond are not shown), so
// that every frame has the size the writer was opened with.
constexpr int kCaptionLines = 4;

const cv::Scalar kObstacle(0, 140, 255), kRobot(200, 80, 0);
const cv::Scalar kEcho(120, 190, 120), kNoEcho(205, 205, 205), kLeftOut(0, 0, 255);

TPoint2D on_robot(const TPose2D& robot, double x, double y) {
  const double c = std::cos(robot.phi), s = std::sin(robot.phi);
  return {robot.x + c * x - s * y, robot.y + s * x + c * y};
}

}  // namespace

RunVideo::RunVideo(const Scenario& sc, const hycar::maps::GridMap& grid,
                   const std::vector<RangeSensorSpec>& sensors)
    : canvas_(grid),
      sensors_(sensors),
      period_(sc.run.video_period_cycles),
      robot_length_(sc.robot.length),
      robot_width_(sc.robot.width),
      size_(even_side(canvas_.background().cols),
            even_side(canvas_.background().rows + kCaptionLines * kLine + kMargin)),
      stream_({.file = sc.file, .section = "run", .key = "video"}, size_, sc.run.video_fps) {
  for (std::size_t i = 0; i < sensors_.size(); ++i)
    sensor_index_[sensors_[i].id] = i;
}

void RunVideo::add(const CycleRecord& c, const World& world, const FrameDrawing& drawing) {
  if (!draws(c.cycle))
    return;
  cv::Mat img = canvas_.background().clone();
  canvas_.draw_cells(img, drawing.layers);
  canvas_.draw_walls(img, world);
  draw_cones(img, c, drawing);
  draw_obstacles(img, world);
  draw_robot(img, c.truth);
  canvas_.draw_lines(img, drawing.layers);
  draw_caption(img, c, world, drawing.captions);
  cv::copyMakeBorder(img, img, 0, size_.height - img.rows, 0, size_.width - img.cols,
                     cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
  stream_.write(img);
}

// Each reading as its sensor saw it from the robot's true pose: a sonar's cone out to the
// range, a beam's line; pale where nothing answered.
void RunVideo::draw_cones(cv::Mat& img, const CycleRecord& c, const FrameDrawing& drawing) const {
  for (int i = 0; i < c.frame->reading_count; ++i) {
    const SR3_Reading& r = c.frame->readings[i];
    const RangeSensorSpec& s = sensors_[sensor_index_.at(r.sensor_id)];
    const auto [origin, axis] = reading_ray(s, r, c.truth);
    const bool left_out = drawing.leaves_out(r.sensor_id, r.beam);
    const cv::Scalar colour = left_out ? kLeftOut : r.range < s.max_range ? kEcho : kNoEcho;
    const double half = s.kind == SR3_SONAR ? s.aperture / 2 : 0.0;
    std::vector<TPoint2D> outline{origin};
    constexpr int kArc = 8;
    for (int k = 0; k <= (half > 0 ? kArc : 0); ++k) {
      const double a = axis - half + 2 * half * k / kArc;
      outline.push_back({origin.x + r.range * std::cos(a), origin.y + r.range * std::sin(a)});
    }
    canvas_.draw_polyline(img, outline, half > 0, colour, left_out ? 2 : 1);
  }
}

void RunVideo::draw_obstacles(cv::Mat& img, const World& world) const {
  const auto& specs = world.obstacles();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (!world.obstacle_present(i))
      continue;
    const TPoint2D at = world.obstacle_position(i);
    const ObstacleSpec& o = specs[i];
    if (o.shape == ObstacleShape::Circle) {
      cv::circle(img, canvas_.px(at),
                 static_cast<int>(std::lround(o.radius * canvas_.pixels_per_metre())), kObstacle,
                 cv::FILLED, cv::LINE_AA);
      continue;
    }
    const TPose2D pose{at.x, at.y, o.theta};
    std::vector<cv::Point> corners;
    for (const auto& [x, y] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}})
      corners.push_back(canvas_.px(on_robot(pose, x * o.length / 2, y * o.width / 2)));
    cv::fillConvexPoly(img, corners, kObstacle, cv::LINE_AA);
  }
}

// The footprint at the true pose, with a line from its centre to its front.
void RunVideo::draw_robot(cv::Mat& img, const TPose2D& pose) const {
  std::vector<cv::Point> corners;
  for (const auto& [x, y] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}})
    corners.push_back(canvas_.px(on_robot(pose, x * robot_length_ / 2, y * robot_width_ / 2)));
  cv::fillConvexPoly(img, corners, kRobot, cv::LINE_AA);
  cv::line(img, canvas_.px({pose.x, pose.y}), canvas_.px(on_robot(pose, robot_length_ / 2, 0)),
           cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

void RunVideo::draw_caption(cv::Mat& img, const CycleRecord& c, const World& world,
                            const std::vector<std::string>& captions) const {
  char head[96];
  std::snprintf(head, sizeof head, "t = %.1f s   cycle %d   collisions %zu", c.frame->time, c.cycle,
                world.collisions().size());
  cv::copyMakeBorder(img, img, kCaptionLines * kLine + kMargin, 0, 0, 0, cv::BORDER_CONSTANT,
                     cv::Scalar(255, 255, 255));
  std::vector<std::string> lines{head};
  lines.insert(lines.end(), captions.begin(), captions.end());
  for (std::size_t i = 0; i < lines.size() && i < kCaptionLines; ++i) {
    cv::putText(img, lines[i], cv::Point(kMargin, kLine * static_cast<int>(i + 1)),
                cv::FONT_HERSHEY_SIMPLEX, kFont, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
}

void RunVideo::finish_into(const fs::path& dir) {
  stream_.finish_into(dir);
}

}  // namespace simrob3d
