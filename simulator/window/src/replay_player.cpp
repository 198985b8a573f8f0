#include "simrob3d/window/replay_player.h"

#include <memory>

namespace simrob3d {

void play_replay(LiveWindow& window, RunReplay& replay, double start_time) {
  auto scene = std::make_shared<RunScene>(replay.scenario(), replay.world_at(0), replay.sensors());
  window.attach(scene, replay.world_at(0).obstacles());
  const auto show = [&](int cycle) {
    window.show(replay.record(cycle), replay.world_at(cycle), replay.drawing(cycle));
  };
  int cycle = replay.cycle_at(start_time);
  show(cycle);
  for (;;) {
    if (const auto to = window.take_seek()) {
      cycle = replay.cycle_at(*to);
      show(cycle);
      continue;
    }
    if (cycle + 1 >= replay.cycles()) {
      window.run_finished();
      if (!window.wait_for_seek())
        return;
      continue;
    }
    // Returns early for a seek, which the next turn takes.
    window.pace(replay.time_of(cycle + 1));
    ++cycle;
    if (window.frame_due())
      show(cycle);
  }
}

}  // namespace simrob3d
