#include "hycar/controller/realtime_scheduler.h"

#include <algorithm>
#include <functional>

namespace hycar::controller {

RealtimeScheduler::RealtimeScheduler(std::vector<Entry> modules) {
  lanes_.reserve(modules.size());
  for (const Entry& e : modules) {
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / e.rate_hz));
    lanes_.push_back({e.module, period, {}, nullptr, 0.0});
  }
  threads_.reserve(lanes_.size());
  for (Lane& lane : lanes_)
    threads_.emplace_back(&RealtimeScheduler::worker, this, std::ref(lane));
}

RealtimeScheduler::~RealtimeScheduler() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_)
    t.join();
}

void RealtimeScheduler::worker(Lane& lane) {
  auto due = Clock::now();
  std::unique_lock lock(mutex_);
  for (;;) {
    // Not before the step is due, and only on a frame not seen yet.
    if (wake_.wait_until(lock, due, [&] { return stopping_; }))
      return;
    wake_.wait(lock, [&] { return stopping_ || !lane.pending.empty(); });
    if (stopping_)
      return;
    const SensorFrame frame = lane.pending.take();
    lock.unlock();
    const auto start = Clock::now();
    std::exception_ptr failure;
    try {
      lane.module->step(frame);
    } catch (...) {
      failure = std::current_exception();
    }
    const auto end = Clock::now();
    lock.lock();
    lane.busy += std::chrono::duration<double>(end - start).count();
    if (failure) {
      lane.failure = failure;
      return;
    }
    // A step that started late (no frame yet, or the module is slower than its rate) does not
    // earn a burst of catching-up steps.
    due = std::max(due + lane.period, start);
  }
}

void RealtimeScheduler::run_cycle(const SensorFrame& frame) {
  {
    std::lock_guard lock(mutex_);
    for (const Lane& lane : lanes_) {
      if (lane.failure)
        std::rethrow_exception(lane.failure);
    }
    for (Lane& lane : lanes_)
      lane.pending.add(frame);
  }
  wake_.notify_all();
}

std::vector<double> RealtimeScheduler::busy_seconds() const {
  std::lock_guard lock(mutex_);
  std::vector<double> out;
  for (const Lane& lane : lanes_)
    out.push_back(lane.busy);
  return out;
}

}  // namespace hycar::controller
