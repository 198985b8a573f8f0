#pragma once

#include <functional>
#include <optional>
#include <string>

#include "simrob3d/view_module.h"

namespace hycar::cli {

// `hycar run --view`: the run on a thread of its own under the live window (see
// simrob3d::ViewModule::run_in_window), from the 3-D view library.
void run_in_window(const std::string& title, bool start_paused,
                   const simrob3d::ViewModule::Run& run);

// `hycar view RUN_DIR`: the finished run in the same window, from `at` seconds (paused there
// when given), from the run's config.ini and cycles.csv.
void view_run(const std::string& run_dir, std::optional<double> at);

}  // namespace hycar::cli
