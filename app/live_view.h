#pragma once

#include <functional>
#include <optional>
#include <string>

#include "simrob3d/frame_sink.h"

namespace hycar::cli {

// Runs `run` on a thread of its own with a live window on it (hycar run --view), the window on
// this thread until it is closed; `run` gets the factory of the window's FrameSink. A run still
// going when the window closes goes on unseen. Without a display: InputError on --view, before
// anything runs. The run's own errors are rethrown here once the window is gone.
void run_in_window(const std::string& title, bool start_paused,
                   const std::function<void(const simrob3d::FrameSinkFactory&)>& run);

}  // namespace hycar::cli

namespace hycar::cli {

// `hycar view RUN_DIR`: the finished run in the same window, from `at` seconds (paused there
// when given), from the run's config.ini and cycles.csv.
void view_run(const std::string& run_dir, std::optional<double> at);

}  // namespace hycar::cli
