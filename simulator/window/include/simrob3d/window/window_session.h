#pragma once

#include <optional>
#include <string>

#include "simrob3d/run_replay.h"
#include "simrob3d/view_module.h"

namespace simrob3d {

// A LiveWindow on this thread, with nanogui's loop drawing it until it is closed, while the run
// (or the replay) goes on a thread of its own. InputError naming `command` when no window can be
// opened here (no display); the work's own errors close the window and are rethrown once it is
// gone. A run still going when the window closes goes on unseen.
void run_in_window(const std::string& title, bool start_paused, const ViewModule::Run& run);
void view_replay(const std::string& title, RunReplay& replay, std::optional<double> at);

}  // namespace simrob3d
