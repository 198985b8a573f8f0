#pragma once

#include "simrob3d/run_replay.h"
#include "simrob3d/window/live_window.h"

namespace simrob3d {

// Shows a finished run in a LiveWindow (hycar view RUN_DIR) from `start_time`: forward at the
// window's speed, paused, stepped, back and jumps, until the window is closed. Called on a
// thread of its own, as a run would be.
void play_replay(LiveWindow& window, RunReplay& replay, double start_time);

}  // namespace simrob3d
