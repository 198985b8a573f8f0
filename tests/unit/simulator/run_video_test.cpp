// The run's video: a short drive of the trajectory driver, decoded back with OpenCV.
#include <unistd.h>
#include <catch2/catch.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdlib>
#include <fstream>

#include "hycar/core/input_error.h"
#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// 45 cycles of the paper's robot driving up the right hallway, with `run` appended to its [run]
// section.
fs::path loop_scenario(const hycar::test::TempDir& dir, const std::string& run) {
  const fs::path path = dir.file("loop.ini");
  std::ofstream(path) << hycar::test::paper_robot_in_trinity()
                      << "[controller]\ntype = trajectory\nwaypoints = 2.23 1.60, 2.23 2.23\n"
                      << "[run]\ncycles = 45\n"
                      << run;
  return path;
}

// Pixels of a decoded frame within `tolerance` of `bgr` in every channel: H.264 is lossy.
int pixels_near(const cv::Mat& frame, const cv::Vec3b& bgr, int tolerance) {
  int n = 0;
  for (auto it = frame.begin<cv::Vec3b>(); it != frame.end<cv::Vec3b>(); ++it) {
    const cv::Vec3b& p = *it;
    if (std::abs(p[0] - bgr[0]) <= tolerance && std::abs(p[1] - bgr[1]) <= tolerance &&
        std::abs(p[2] - bgr[2]) <= tolerance)
      ++n;
  }
  return n;
}

// The mean position of the robot's blue footprint in a frame.
cv::Point2d robot_in(const cv::Mat& frame) {
  cv::Mat blue;
  cv::inRange(frame, cv::Scalar(150, 40, 0), cv::Scalar(255, 130, 60), blue);
  const cv::Moments m = cv::moments(blue, true);
  REQUIRE(m.m00 > 20);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

}  // namespace

TEST_CASE("a run with video writes run.mp4, one frame every period, and the same records",
          "[video]") {
  hycar::test::TempDir dir;
  const auto sc = hycar::experiment::ExperimentScenario::load(
      loop_scenario(dir, "video = true\nvideo_period_cycles = 10\n"));
  REQUIRE(sc.sim.run.video == simrob3d::VideoMode::TopDown);
  auto without = sc;
  without.sim.run.video = simrob3d::VideoMode::Off;
  hycar::experiment::run_scenario(sc, 3, dir.file("with"));
  hycar::experiment::run_scenario(without, 3, dir.file("without"));

  CHECK_FALSE(fs::exists(dir.file("without") / "run.mp4"));
  for (const char* f :
       {"cycles.csv", "metrics.json", "trajectory_true.tum", "trajectory_est.tum", "figure.png"}) {
    INFO(f);
    CHECK(hycar::test::read_file(dir.file("with") / f) ==
          hycar::test::read_file(dir.file("without") / f));
  }

  cv::VideoCapture video((dir.file("with") / "run.mp4").string(), cv::CAP_FFMPEG);
  REQUIRE(video.isOpened());
  std::vector<cv::Mat> frames;
  for (cv::Mat f; video.read(f);)
    frames.push_back(f.clone());
  // Cycles 0, 10, 20, 30 and 40.
  REQUIRE(frames.size() == 5);
  // As wide as the figure's map (rounded up to even), with a caption band above the map.
  const cv::Mat figure = cv::imread((dir.file("with") / "figure.png").string());
  const int even_width = figure.cols + figure.cols % 2;
  for (const cv::Mat& f : frames) {
    CHECK(f.cols == even_width);
    CHECK(f.rows % 2 == 0);
  }
  // The map's occupied cells (grey) and free space (white) are there, and the robot has moved.
  const int area = frames[0].cols * frames[0].rows;
  CHECK(pixels_near(frames[0], {90, 90, 90}, 20) > area / 50);
  CHECK(pixels_near(frames[0], {255, 255, 255}, 10) > area / 10);
  const cv::Point2d start = robot_in(frames.front()), end = robot_in(frames.back());
  CHECK(cv::norm(end - start) > 5);
  // Up, as the loop drives: image rows grow downwards.
  CHECK(end.y < start.y);
  // No temporary video of this process is left behind.
  const std::string ours = "hycar-video-" + std::to_string(::getpid()) + "-";
  int left = 0;
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
    left += e.path().filename().string().rfind(ours, 0) == 0 ? 1 : 0;
  CHECK(left == 0);
}

TEST_CASE("a bad video key is refused by name", "[video][bad-input]") {
  hycar::test::TempDir dir;
  try {
    hycar::experiment::ExperimentScenario::load(loop_scenario(dir, "video_period_cycles = 0\n"));
    FAIL("no error");
  } catch (const hycar::InputError& e) {
    CHECK_THAT(e.what(), Contains("[run] video_period_cycles"));
  }
}

TEST_CASE("a video that cannot be written stops the run before it starts, naming the key",
          "[video][bad-input]") {
  hycar::test::TempDir dir;
  const auto sc = hycar::experiment::ExperimentScenario::load(loop_scenario(dir, "video = true\n"));
  // No file can be created in /proc, so the writer does not open.
  const char* before = std::getenv("TMPDIR");
  const std::string saved = before ? before : "";
  ::setenv("TMPDIR", "/proc", 1);
  std::string error = "no error";
  try {
    hycar::experiment::run_scenario(sc, 1, dir.file("run"));
  } catch (const hycar::InputError& e) {
    error = e.what();
  }
  if (before)
    ::setenv("TMPDIR", saved.c_str(), 1);
  else
    ::unsetenv("TMPDIR");
  CHECK_THAT(error, Contains("[run] video") && Contains("cannot encode"));
  CHECK_FALSE(fs::exists(dir.file("run")));
}
