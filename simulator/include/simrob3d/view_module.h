#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "hycar/core/input_error.h"
#include "simrob3d/frame_sink.h"

namespace simrob3d {

class RunReplay;

// The views of a run that need MRPT's OpenGL and GUI stack: the 3-D video ([run] video = 3d),
// the live window (hycar run --view) and the replay (hycar view). They live in a shared library
// of their own, lib/libsimrob3d_view.so beside the program's bin/, loaded the first time one is
// asked for: a program that never shows one (every batch run) neither links nor starts the
// display libraries, which cost each process 0.16 s and 14 MiB at start-up.
struct ViewModule {
  using Run = std::function<void(const FrameSinkFactory&)>;
  // The 3-D video's sink; InputError naming [run] video when no offscreen context can be made.
  std::unique_ptr<FrameSink> (*make_video_3d)(const FrameSinkContext& context);
  // Runs `run` on a thread of its own, with the window's FrameSink factory, while the window is
  // drawn on this thread until it is closed; the run's errors are rethrown once it is gone.
  void (*run_in_window)(const std::string& title, bool start_paused, const Run& run);
  // A finished run in the same window, from `at` seconds (paused there when given).
  void (*view_replay)(const std::string& title, RunReplay& replay, std::optional<double> at);
};

// What the library and the program must agree on: bumped whenever ViewModule changes. The
// library is built with the program, so a mismatch is a stale build, said in one line.
inline constexpr int kViewModuleVersion = 1;

// The module, loaded once per process. InputError naming `asked_by` (the option or command that
// wants a view) when the library is missing or does not load.
const ViewModule& view_module(const hycar::InputLocation& asked_by);

// Where view_module() looks for the library.
std::filesystem::path view_module_path();

}  // namespace simrob3d

// The library's entry points, looked up by name with dlsym.
extern "C" int simrob3d_view_module_version();
extern "C" const simrob3d::ViewModule* simrob3d_view_module();
