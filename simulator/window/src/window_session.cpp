#include "simrob3d/window/window_session.h"

#include <cstdlib>
#include <exception>
#include <functional>
#include <memory>
#include <thread>

#include "simrob3d/window/live_window.h"
#include "simrob3d/window/replay_player.h"

namespace simrob3d {

namespace {

bool display_named() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wayland && *wayland);
}

hycar::InputError no_display(const std::string& command, const std::string& why) {
  return hycar::InputError({.key = command}, "no display to open the window on (" + why +
                                                 "): run it under xvfb-run, or without a window");
}

void in_window(const std::string& command, const std::function<std::unique_ptr<LiveWindow>()>& make,
               const std::function<void(LiveWindow&)>& work) {
  if (!display_named())
    throw no_display(command, "neither DISPLAY nor WAYLAND_DISPLAY is set");
  std::unique_ptr<LiveWindow> window;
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

void run_in_window(const std::string& title, bool start_paused, const ViewModule::Run& run) {
  in_window(
      "--view", [&] { return std::make_unique<LiveWindow>(title, start_paused); },
      [&](LiveWindow& window) {
        run([&window](const FrameSinkContext& context) {
          return std::make_unique<LiveSink>(context, window);
        });
      });
}

void view_replay(const std::string& title, RunReplay& replay, std::optional<double> at) {
  const double duration = replay.time_of(replay.cycles() - 1);
  in_window(
      "hycar view", [&] { return std::make_unique<LiveWindow>(title, at.has_value(), duration); },
      [&](LiveWindow& window) { play_replay(window, replay, at.value_or(0)); });
}

}  // namespace simrob3d
