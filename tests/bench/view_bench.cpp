// Frames of the run's 3-D scene (issue 27): the live window's frame under Xvfb with Mesa's
// software renderer, against the target of 30 frames per second, and one offscreen frame of the
// 3-D video (two cameras), against the top-down video's frame in the same run. The window needs
// a display: run as xvfb-run -a -s "-screen 0 1280x800x24" ./build/bin/hycar_bench "[view]".
#include "simrob3d/window/live_window.h"  // first: nanogui brings its OpenGL headers

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"

namespace fs = std::filesystem;

namespace {

// The Trinity tour's first 50 cycles, filmed `how`.
fs::path tour(const std::string& how) {
  const fs::path dir = fs::temp_directory_path() / "hycar-bench-view";
  fs::create_directories(dir);
  const fs::path path = dir / (how + ".ini");
  std::ofstream(path) << "@include " HYCAR_SOURCE_DIR "/config/navigation/trinity-tour.ini\n"
                      << "[run]\ncycles = 50\nvideo = " << how << "\nvideo_period_cycles = 1\n";
  return path;
}

// The live window's frame, the scene of a finished 50-cycle tour in it.
void time_window_frame() {
  nanogui::init();
  {
    simrob3d::LiveWindow window("hycar bench");
    window.setVisible(true);
    window.set_speed(0);
    const auto sc = hycar::experiment::ExperimentScenario::load(tour("false").string());
    hycar::experiment::run_scenario(sc, 1, fs::temp_directory_path() / "hycar-bench-view" / "live",
                                    nullptr,
                                    {.live = [&window](const simrob3d::FrameSinkContext& c) {
                                      return std::make_unique<simrob3d::LiveSink>(c, window);
                                    }});
    BENCHMARK("live window: one frame of the tour, 1024 x 720") {
      window.onIdleLoopTasks();
      window.drawAll();
      return window.finished();
    };
    window.setVisible(false);
  }
  nanogui::shutdown();
}

}  // namespace

TEST_CASE("the run's 3-D scene: a live window frame, a 3-D video frame", "[bench][view]") {
  // The window first: its GLX context and the videos' EGL ones do not share a thread well.
  if (!std::getenv("DISPLAY"))
    WARN("no display: the live window's frame is not timed (run under xvfb-run)");
  else
    time_window_frame();
  // The videos: 50 frames each, whole runs, so the difference is the frames' cost.
  for (const std::string how : {"true", "3d"}) {
    const auto sc = hycar::experiment::ExperimentScenario::load(tour(how).string());
    const fs::path out = fs::temp_directory_path() / "hycar-bench-view" / ("run-" + how);
    BENCHMARK("50 cycles filmed every cycle, video = " + how) {
      return hycar::experiment::run_scenario(sc, 1, out).size();
    };
  }
}
