#include "simrob3d/scene/video_3d.h"

#include <mrpt/img/CImage.h>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <string>

#include "hycar/core/input_error.h"
#include "simrob3d/scenario.h"
#include "simrob3d/world.h"

namespace simrob3d {

namespace {

hycar::InputLocation video_key(const Scenario& sc) {
  return {.file = sc.file, .section = "run", .key = "video"};
}

// An offscreen OpenGL context of the renderer's own (EGL, no display needed).
std::unique_ptr<mrpt::opengl::CFBORender> make_renderer(const Scenario& sc) {
  try {
    return std::make_unique<mrpt::opengl::CFBORender>(Video3d::kViewWidth, Video3d::kViewHeight);
  } catch (const std::exception& e) {
    throw hycar::InputError(video_key(sc),
                            std::string("3d: cannot render offscreen here (") + e.what() + ")");
  }
}

}  // namespace

Video3d::Video3d(const FrameSinkContext& context)
    : scene_(context.scenario, context.world, context.sensors),
      period_(context.scenario.run.video_period_cycles),
      renderer_(make_renderer(context.scenario)),
      stream_(video_key(context.scenario), cv::Size(2 * kViewWidth, kViewHeight + kCaptionHeight),
              context.scenario.run.video_fps) {}

cv::Mat Video3d::render(const mrpt::opengl::CCamera& camera) {
  renderer_->setCamera(scene_.scene(), camera);
  mrpt::img::CImage picture;
  renderer_->render_RGB(scene_.scene(), picture);
  // Top row first, BGR: OpenCV's own layout (the scene tests project points into it).
  return picture.asCvMat<cv::Mat>(mrpt::img::DEEP_COPY);
}

void Video3d::add(const CycleRecord& c, const World& world, const FrameDrawing& drawing) {
  if (!draws(c.cycle))
    return;
  scene_.show(c, world, drawing);
  cv::Mat views;
  cv::hconcat(render(scene_.chase_camera()), render(scene_.fixed_camera()), views);
  cv::Mat frame(kCaptionHeight, views.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  char head[96];
  std::snprintf(head, sizeof head, "t = %.1f s   cycle %d   collisions %zu",
                c.frame ? c.frame->time : 0.0, c.cycle, world.collisions().size());
  std::string rest;
  for (const std::string& line : drawing.captions)
    rest += (rest.empty() ? "" : "   ") + line;
  cv::putText(frame, head, cv::Point(8, 22), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(frame, rest, cv::Point(8, 46), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::vconcat(frame, views, frame);
  stream_.write(frame);
}

std::unique_ptr<FrameSink> make_video_3d(const FrameSinkContext& context) {
  return std::make_unique<Video3d>(context);
}

}  // namespace simrob3d
