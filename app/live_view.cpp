#include "live_view.h"

#include <cstdlib>
#include <exception>
#include <memory>
#include <thread>

#include "hycar/core/input_error.h"
#include "simrob3d/window/live_window.h"

namespace hycar::cli {

namespace {

bool display_named() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wayland && *wayland);
}

InputError no_display(const std::string& why) {
  return InputError({.key = "--view"}, "no display to open the window on (" + why +
                                           "): run without --view, or under xvfb-run");
}

}  // namespace

void run_in_window(const std::string& title, bool start_paused,
                   const std::function<void(const simrob3d::FrameSinkFactory&)>& run) {
  if (!display_named())
    throw no_display("neither DISPLAY nor WAYLAND_DISPLAY is set");
  std::unique_ptr<simrob3d::LiveWindow> window;
  try {
    nanogui::init();
    window = std::make_unique<simrob3d::LiveWindow>(title, start_paused);
  } catch (const std::exception& e) {
    throw no_display(e.what());
  }
  window->drawAll();
  window->setVisible(true);
  std::exception_ptr failed;
  std::thread worker([&] {
    try {
      run([&](const simrob3d::FrameSinkContext& context) {
        return std::make_unique<simrob3d::LiveSink>(context, *window);
      });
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

}  // namespace hycar::cli
