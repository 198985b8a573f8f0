#pragma once

#include <mrpt/opengl/CFBORender.h>

#include <memory>

#include "simrob3d/frame_sink.h"
#include "simrob3d/mp4_stream.h"
#include "simrob3d/scene/run_scene.h"

namespace simrob3d {

// The run's video in 3-D ([run] video = 3d): every video_period_cycles cycles the RunScene,
// rendered offscreen (MRPT's CFBORender, an EGL context of its own, no display) from the chase
// camera beside the fixed one, under a caption with the time and the observers' lines.
class Video3d final : public FrameSink {
 public:
  // InputError naming [run] video when no offscreen OpenGL context can be made here or the
  // video cannot be encoded.
  explicit Video3d(const FrameSinkContext& context);

  bool draws(int cycle) const override { return cycle % period_ == 0; }
  void add(const CycleRecord& cycle, const World& world, const FrameDrawing& drawing) override;
  void finish_into(const std::filesystem::path& dir) override { stream_.finish_into(dir); }

  static constexpr int kViewWidth = 640, kViewHeight = 480, kCaptionHeight = 60;

 private:
  // One camera's picture of the scene as it stands, BGR.
  cv::Mat render(const mrpt::opengl::CCamera& camera);

  RunScene scene_;
  int period_;
  std::unique_ptr<mrpt::opengl::CFBORender> renderer_;
  Mp4Stream stream_;
};

// The factory for RunHooks::video_3d.
std::unique_ptr<FrameSink> make_video_3d(const FrameSinkContext& context);

}  // namespace simrob3d
