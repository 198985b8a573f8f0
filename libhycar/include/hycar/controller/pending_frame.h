#pragma once

#include <optional>

#include "hycar/core/sensor_frame.h"

namespace hycar::controller {

// The frames a free-running module has not taken yet, folded into one, so that a module slower
// than the frames sees each frame's odometry exactly once: the newest frame's cycle, time and
// readings, the composition of every increment since the module's last step, and a bump if any
// of the frames had one.
class PendingFrame {
 public:
  void add(const SensorFrame& frame);
  bool empty() const { return !frame_; }
  // The folded frame; empties the backlog. Must not be empty.
  SensorFrame take();

 private:
  std::optional<SensorFrame> frame_;
};

}  // namespace hycar::controller
