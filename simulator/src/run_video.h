#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "figure_canvas.h"
#include "simrob3d/cycle_observer.h"
#include "simrob3d/frame_sink.h"
#include "simrob3d/mp4_stream.h"
#include "simrob3d/range_sensor.h"

namespace hycar::maps {
class GridMap;
}

namespace simrob3d {

class World;
struct Scenario;

// The run's video ([run] video): one top-down frame every video_period_cycles cycles, of the map,
// the world's walls and obstacles where they stand, the robot at its true pose, the cones of the
// readings its controller got and what the observers draw, under a caption with the simulated
// time, encoded as the run goes (Mp4Stream).
class RunVideo final : public FrameSink {
 public:
  // Opens the writer: InputError naming the scenario's [run] video when OpenCV cannot encode here.
  RunVideo(const Scenario& scenario, const hycar::maps::GridMap& grid,
           const std::vector<RangeSensorSpec>& sensors);
  RunVideo(const RunVideo&) = delete;
  RunVideo& operator=(const RunVideo&) = delete;

  bool draws(int cycle) const override { return cycle % period_ == 0; }
  void add(const CycleRecord& cycle, const World& world, const FrameDrawing& drawing) override;
  // Ends the stream and moves it to dir/run.mp4.
  void finish_into(const std::filesystem::path& dir) override;

 private:
  void draw_cones(cv::Mat& img, const CycleRecord& cycle, const FrameDrawing& drawing) const;
  void draw_obstacles(cv::Mat& img, const World& world) const;
  void draw_robot(cv::Mat& img, const mrpt::math::TPose2D& pose) const;
  void draw_caption(cv::Mat& img, const CycleRecord& cycle, const World& world,
                    const std::vector<std::string>& captions) const;

  FigureCanvas canvas_;
  const std::vector<RangeSensorSpec>& sensors_;
  std::map<int, std::size_t> sensor_index_;  // sensor id -> index in sensors_
  int period_;
  double robot_length_, robot_width_;
  cv::Size size_;
  Mp4Stream stream_;
};

}  // namespace simrob3d
