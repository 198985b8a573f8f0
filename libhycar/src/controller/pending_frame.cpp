#include "hycar/controller/pending_frame.h"

#include <utility>

#include "hycar/core/odometry.h"

namespace hycar::controller {

void PendingFrame::add(const SensorFrame& frame) {
  if (!frame_) {
    frame_ = frame;
    return;
  }
  const Odometry odometry = compose(frame_->odometry, frame.odometry);
  const bool bumped = frame_->bumped || frame.bumped;
  *frame_ = frame;
  frame_->odometry = odometry;
  frame_->bumped = bumped;
}

SensorFrame PendingFrame::take() {
  SensorFrame out = std::move(*frame_);
  frame_.reset();
  return out;
}

}  // namespace hycar::controller
