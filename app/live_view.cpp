#include "live_view.h"

#include <cstdlib>
#include <exception>
#include <memory>
#include <thread>

#include "hycar/core/input_error.h"
#include "hycar/experiment/experiment_scenario.h"
#include "simrob3d/run_replay.h"
#include "simrob3d/window/live_window.h"
#include "simrob3d/window/replay_player.h"

namespace hycar::cli {

namespace {

bool display_named() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wayland && *wayland);
}

InputError no_display(const std::string& command, const std::string& why) {
  return InputError({.key = command}, "no display to open the window on (" + why +
                                          "): run it under xvfb-run, or without a window");
}

// Opens a window made by `make` and runs `work` on a thread of its own while nanogui's loop
// draws it here; the work's errors close the window and are rethrown once it is gone.
void in_window(const std::string& command,
               const std::function<std::unique_ptr<simrob3d::LiveWindow>()>& make,
               const std::function<void(simrob3d::LiveWindow&)>& work) {
  if (!display_named())
    throw no_display(command, "neither DISPLAY nor WAYLAND_DISPLAY is set");
  std::unique_ptr<simrob3d::LiveWindow> window;
  try {
    nanogui::init();
    window = make();
  } catch (const std::exception& e) {
    throw no_display(command, e.what());
  }
  window->drawAll();
  window->setVisible(true);
  std::exception_ptr failed;
  std::thread worker([&] {
    try {
      work(*window);
    } catch (...) {
      failed = std::current_exception();
      window->request_close();
    }
  });
  nanogui::mainloop(16);
  window->detach();
  worker.join();
  window.reset();
  nanogui::shutdown();
  if (failed)
    std::rethrow_exception(failed);
}

}  // namespace

void run_in_window(const std::string& title, bool start_paused,
                   const std::function<void(const simrob3d::FrameSinkFactory&)>& run) {
  in_window(
      "--view", [&] { return std::make_unique<simrob3d::LiveWindow>(title, start_paused); },
      [&](simrob3d::LiveWindow& window) {
        run([&window](const simrob3d::FrameSinkContext& context) {
          return std::make_unique<simrob3d::LiveSink>(context, window);
        });
      });
}

void view_run(const std::string& run_dir, std::optional<double> at) {
  const std::filesystem::path dir(run_dir);
  const auto sc = experiment::ExperimentScenario::load((dir / "config.ini").string());
  simrob3d::RunReplay replay(sc.sim, dir);
  const double duration = replay.time_of(replay.cycles() - 1);
  in_window(
      "hycar view",
      [&] {
        return std::make_unique<simrob3d::LiveWindow>("hycar view " + run_dir, at.has_value(),
                                                      duration);
      },
      [&](simrob3d::LiveWindow& window) { simrob3d::play_replay(window, replay, at.value_or(0)); });
}

}  // namespace hycar::cli
