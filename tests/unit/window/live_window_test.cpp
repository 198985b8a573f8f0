// The live window (hycar run --view), for real, on a display: these cases are hidden from the
// default run and run under xvfb-run as the ctest entry "window" (tests/CMakeLists.txt).
#include "simrob3d/window/live_window.h"  // first: nanogui brings its OpenGL headers

#include <catch2/catch.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>
#include <sstream>
#include <thread>

#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"
#include "simrob3d/run_replay.h"
#include "simrob3d/scene/camera_geometry.h"
#include "simrob3d/window/live_window.h"
#include "simrob3d/window/replay_player.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using simrob3d::LiveWindow;

namespace {

const std::string kSource = HYCAR_SOURCE_DIR;

// The paper's robot driven up the right hallway of Trinity, a crate standing in the arena.
fs::path drive_scenario(const hycar::test::TempDir& dir, int cycles) {
  const fs::path path = dir.file("drive.ini");
  std::ofstream(path) << "@include " << kSource << "/config/defaults/paper-robot.ini\n"
                      << "[world]\nmap = " << kSource << "/maps/trinity.dxf\n"
                      << "[controller]\ntype = trajectory\nwaypoints = 2.23 1.60, 2.23 2.23\n"
                      << "[obstacle.crate]\nshape = box\nx = 1.2\ny = 0.4\nlength = 0.1\n"
                      << "width = 0.1\n"
                      << "[run]\ncycles = " << cycles << "\n";
  return path;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Turns nanogui's loop as its mainloop does, until `done` holds (or about 20 s have passed).
template <class Done>
void pump(LiveWindow& window, Done done) {
  for (int i = 0; i < 2000 && !done(); ++i) {
    window.onIdleLoopTasks();
    window.drawAll();
    glfwPollEvents();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// A run of `scenario` on its own thread, shown in `window`.
std::thread run_shown(LiveWindow& window, const fs::path& scenario, const fs::path& out) {
  return std::thread([&window, scenario, out] {
    const auto sc = hycar::experiment::ExperimentScenario::load(scenario.string());
    hycar::experiment::run_scenario(sc, 1, out, nullptr,
                                    {.live = [&window](const simrob3d::FrameSinkContext& c) {
                                      return std::make_unique<simrob3d::LiveSink>(c, window);
                                    }});
  });
}

// The window's 3-D view drawn once more and read back before it is shown, top row first, RGB.
cv::Mat picture_of(LiveWindow& window) {
  glfwMakeContextCurrent(window.glfwWindow());
  const nanogui::Vector2i size = window.size();
  glViewport(0, 0, size.x(), size.y());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  window.drawContents();
  glFinish();
  cv::Mat rgb(size.y(), size.x(), CV_8UC3);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x(), size.y(), GL_RGB, GL_UNSIGNED_BYTE, rgb.data);
  cv::Mat flipped;
  cv::flip(rgb, flipped, 0);
  return flipped;
}

}  // namespace

TEST_CASE("live window: opens on a run and shows the robot where it stands", "[.window]") {
  const hycar::test::TempDir dir;
  nanogui::init();
  {
    // At 1x every cycle is shown, the last one too.
    LiveWindow window("hycar test");
    window.setVisible(true);
    std::thread run = run_shown(window, drive_scenario(dir, 20), dir.file("run"));
    pump(window, [&] { return window.finished(); });
    run.join();
    REQUIRE(window.finished());
    // The robot as last shown, where the camera the window draws with puts it.
    window.onIdleLoopTasks();
    window.drawAll();
    const cv::Mat picture = picture_of(window);
    const auto pose = window.shown_robot();
    CHECK(pose.y > 1.3);  // it has driven up the hallway
    const auto pixel =
        simrob3d::CameraGeometry{window.view_camera(), picture.cols, picture.rows}.project(
            {pose.x, pose.y, 0.10});
    REQUIRE(pixel);
    INFO("robot at " << pose.x << ", " << pose.y << ": pixel " << pixel->x << ", " << pixel->y);
    const cv::Vec3b rgb =
        picture.at<cv::Vec3b>(static_cast<int>(pixel->y), static_cast<int>(pixel->x));
    const auto* want = simrob3d::RunScene::kRobotRgb;
    CHECK(std::abs(rgb[0] - want[0]) < 40);
    CHECK(std::abs(rgb[1] - want[1]) < 40);
    CHECK(std::abs(rgb[2] - want[2]) < 40);
    window.setVisible(false);
  }
  nanogui::shutdown();
}

TEST_CASE("live window: a dragged obstacle is an event that repeats the run without the window",
          "[.window]") {
  const hycar::test::TempDir dir;
  const fs::path scenario = drive_scenario(dir, 40);
  nanogui::init();
  {
    LiveWindow window("hycar test", /*start_paused=*/true);
    window.setVisible(true);
    window.set_follow(false);
    std::thread run = run_shown(window, scenario, dir.file("live"));
    // The first cycle is shown and held: drag the crate from where it stands into the hallway ahead
    // of the robot, (2.23, 2.1), where its sonars meet it.
    pump(window, [&] { return window.shown_robot().x != 0; });
    window.onIdleLoopTasks();
    window.drawAll();
    const nanogui::Vector2i size = window.size();
    const simrob3d::CameraGeometry view{window.view_camera(), size.x(), size.y()};
    const auto from = view.project({1.2, 0.4, 0});
    const auto to = view.project({2.23, 2.1, 0});
    REQUIRE(from);
    REQUIRE(to);
    REQUIRE(window.press(from->x, from->y));
    window.move((from->x + to->x) / 2, (from->y + to->y) / 2);
    window.release(to->x, to->y);
    window.set_speed(0);
    window.set_paused(false);
    pump(window, [&] { return window.finished(); });
    run.join();
    window.setVisible(false);
  }
  nanogui::shutdown();

  const std::string config = slurp(dir.file("live/config.ini"));
  REQUIRE_THAT(config, Catch::Contains("[event.live-1]"));
  const auto replayed =
      hycar::experiment::ExperimentScenario::load(dir.file("live/config.ini").string());
  REQUIRE(replayed.sim.events.size() == 1);
  const auto& e = replayed.sim.events.front();
  CHECK(e.obstacle == "crate");
  CHECK(e.action == simrob3d::EventAction::MoveTo);
  CHECK(e.x == Approx(2.23).margin(1e-6));
  CHECK(e.y == Approx(2.1).margin(1e-6));
  // The run again from its config.ini, with no window: the same cycles, byte for byte.
  hycar::experiment::run_scenario(replayed, 1, dir.file("replay"));
  CHECK(slurp(dir.file("replay/cycles.csv")) == slurp(dir.file("live/cycles.csv")));
  // A replay of the files puts the crate where the hand left it.
  simrob3d::RunReplay replay(replayed.sim, dir.file("live"));
  const auto crate = replay.world_at(5).obstacle_position(0);
  CHECK(crate.x == Approx(2.23).margin(1e-6));
  CHECK(crate.y == Approx(2.1).margin(1e-6));
  // And the move mattered: without it the crate stays where it was.
  hycar::experiment::run_scenario(hycar::experiment::ExperimentScenario::load(scenario.string()), 1,
                                  dir.file("untouched"));
  CHECK(slurp(dir.file("untouched/cycles.csv")) != slurp(dir.file("live/cycles.csv")));
}

TEST_CASE("hycar view: a finished run opens at a given time, and jumps back", "[.window]") {
  const hycar::test::TempDir dir;
  const fs::path scenario = drive_scenario(dir, 30);
  hycar::experiment::run_scenario(hycar::experiment::ExperimentScenario::load(scenario.string()), 1,
                                  dir.file("run"));
  const auto sc =
      hycar::experiment::ExperimentScenario::load(dir.file("run/config.ini").string()).sim;
  simrob3d::RunReplay expected(sc, dir.file("run"));
  simrob3d::RunReplay replay(sc, dir.file("run"));
  const auto pose_at = [&](int cycle) { return expected.record(cycle).truth; };
  nanogui::init();
  {
    LiveWindow window("hycar view test", /*start_paused=*/true, replay.time_of(29));
    window.setVisible(true);
    std::thread play([&] { simrob3d::play_replay(window, replay, 1.5); });
    pump(window, [&] { return window.shown_robot() == pose_at(15); });
    CHECK(window.shown_robot() == pose_at(15));
    window.seek(0.5);
    pump(window, [&] { return window.shown_robot() == pose_at(5); });
    CHECK(window.shown_robot() == pose_at(5));
    // One step forward from there.
    window.step_once();
    pump(window, [&] { return window.shown_robot() == pose_at(6); });
    CHECK(window.shown_robot() == pose_at(6));
    window.detach();
    play.join();
    window.setVisible(false);
  }
  nanogui::shutdown();
}
