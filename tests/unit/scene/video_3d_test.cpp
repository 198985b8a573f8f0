// The run's 3-D scene and video: rendered offscreen (EGL, no display), decoded back with OpenCV.
#include <catch2/catch.hpp>

#include <mrpt/img/CImage.h>
#include <mrpt/opengl/CFBORender.h>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <fstream>

#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"
#include "simrob3d/scenario.h"
#include "simrob3d/scene/camera_geometry.h"
#include "simrob3d/scene/run_scene.h"
#include "simrob3d/scene/video_3d.h"
#include "simrob3d/world.h"
#include "support/paths.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using mrpt::math::TPose2D;
using simrob3d::RunScene;

namespace {

// A 2 x 2 m square room with the paper's robot.
struct Room {
  simrob3d::Scenario scenario;
  simrob3d::World world;
  Room() {
    world.add_walls({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
    scenario.world.wall_height = 0.3;
  }
};

// The picture of the scene from `camera`, and where (x, y, z) falls in it.
struct Picture {
  cv::Mat bgr;
  cv::Point2f at;
};

Picture picture_of(mrpt::opengl::CFBORender& renderer, const RunScene& scene,
                   const mrpt::opengl::CCamera& camera, double x, double y, double z) {
  renderer.setCamera(scene.scene(), camera);
  mrpt::img::CImage image;
  renderer.render_RGB(scene.scene(), image);
  Picture p{image.asCvMat<cv::Mat>(mrpt::img::DEEP_COPY), {}};
  const auto at = simrob3d::CameraGeometry{camera, p.bgr.cols, p.bgr.rows}.project({x, y, z});
  REQUIRE(at);
  p.at = cv::Point2f(static_cast<float>(at->x), static_cast<float>(at->y));
  return p;
}

bool robot_colour(const cv::Vec3b& bgr) {
  const auto* rgb = RunScene::kRobotRgb;
  return std::abs(bgr[2] - rgb[0]) < 40 && std::abs(bgr[1] - rgb[1]) < 40 &&
         std::abs(bgr[0] - rgb[2]) < 40;
}

simrob3d::CycleRecord at(const TPose2D& pose) {
  simrob3d::CycleRecord c;
  c.truth = pose;
  return c;
}

}  // namespace

TEST_CASE("3-D scene: a picture shows the robot where it stands", "[scene]") {
  Room room;
  RunScene scene(room.scenario, room.world, {});
  // One renderer for the scene: its objects' buffers belong to the context that drew them.
  mrpt::opengl::CFBORender renderer(320, 240);
  const double top = room.scenario.world.sensor_height;
  for (const TPose2D pose : {TPose2D{0.5, 0.5, 0.3}, TPose2D{1.4, 1.2, 2.0}}) {
    scene.show(at(pose), room.world, {});
    CHECK(scene.robot_pose() == pose);
    // From the fixed camera over the room: its pixel, found by projecting the body's top
    // centre through the camera the render used.
    const Picture fixed = picture_of(renderer, scene, scene.fixed_camera(), pose.x, pose.y, top);
    INFO("robot at " << pose.x << ", " << pose.y << ": pixel " << fixed.at.x << ", " << fixed.at.y);
    REQUIRE(fixed.at.x >= 0);
    REQUIRE(fixed.at.y >= 0);
    REQUIRE(fixed.at.x < fixed.bgr.cols);
    REQUIRE(fixed.at.y < fixed.bgr.rows);
    CHECK(robot_colour(fixed.bgr.at<cv::Vec3b>(cv::Point(fixed.at))));
    // The other pose's pixel shows no robot.
    const TPose2D other = pose.x < 1 ? TPose2D{1.4, 1.2, 0} : TPose2D{0.5, 0.5, 0};
    const Picture elsewhere =
        picture_of(renderer, scene, scene.fixed_camera(), other.x, other.y, top);
    CHECK_FALSE(robot_colour(elsewhere.bgr.at<cv::Vec3b>(cv::Point(elsewhere.at))));
    // The chase camera looks at the robot: it fills the middle of its picture.
    const Picture chase = picture_of(renderer, scene, scene.chase_camera(), pose.x, pose.y, top);
    CHECK(std::abs(chase.at.x - chase.bgr.cols / 2.0) < 2);
    CHECK(robot_colour(chase.bgr.at<cv::Vec3b>(cv::Point(chase.at))));
  }
}

TEST_CASE("3-D video: one frame per video period, both cameras side by side", "[scene]") {
  const hycar::test::TempDir dir;
  const fs::path ini = dir.file("loop.ini");
  std::ofstream(ini) << hycar::test::paper_robot_in_trinity()
                     << "[controller]\ntype = trajectory\nwaypoints = 2.23 1.60, 2.23 2.23\n"
                     << "[run]\ncycles = 45\nvideo = 3d\nvideo_period_cycles = 10\n";
  const auto sc = hycar::experiment::ExperimentScenario::load(ini.string());
  hycar::experiment::run_scenario(sc, 1, dir.file("run"));
  cv::VideoCapture video(dir.file("run/run.mp4").string());
  REQUIRE(video.isOpened());
  int frames = 0;
  cv::Mat frame, first;
  while (video.read(frame)) {
    if (frames++ == 0)
      first = frame.clone();
  }
  // Cycles 0, 10, 20, 30 and 40.
  CHECK(frames == 5);
  CHECK(first.cols == 2 * simrob3d::Video3d::kViewWidth);
  CHECK(first.rows == simrob3d::Video3d::kViewHeight + simrob3d::Video3d::kCaptionHeight);
}

TEST_CASE("3-D scene: the floor point under a pixel is the point that projects there", "[scene]") {
  Room room;
  RunScene scene(room.scenario, room.world, {});
  for (const auto& camera : {scene.fixed_camera(), scene.chase_camera()}) {
    const simrob3d::CameraGeometry g{camera, 640, 480};
    for (const mrpt::math::TPoint3D p : {mrpt::math::TPoint3D{0.4, 0.7, 0}, {1.5, 1.1, 0}}) {
      const auto pixel = g.project(p);
      REQUIRE(pixel);
      const auto back = g.floor_point(pixel->x, pixel->y);
      REQUIRE(back);
      CHECK(back->x == Approx(p.x).margin(1e-9));
      CHECK(back->y == Approx(p.y).margin(1e-9));
    }
    // Straight up out of the picture's top edge there is no floor.
    CHECK_FALSE(g.floor_point(320, -100000));
  }
}
