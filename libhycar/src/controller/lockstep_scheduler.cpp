#include "hycar/controller/lockstep_scheduler.h"

namespace hycar::controller {

LockstepScheduler::LockstepScheduler(std::vector<Entry> modules, std::function<void()> commit,
                                     bool threaded)
    : modules_(std::move(modules)),
      commit_(std::move(commit)),
      failures_(modules_.size()),
      busy_(modules_.size(), 0.0) {
  if (!threaded)
    return;
  for (std::size_t i = 0; i < modules_.size(); ++i)
    threads_.emplace_back(&LockstepScheduler::worker, this, i);
}

LockstepScheduler::~LockstepScheduler() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (auto& t : threads_)
    t.join();
}

void LockstepScheduler::worker(std::size_t i) {
  std::uint64_t seen = 0;
  for (;;) {
    const SensorFrame* frame = nullptr;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_)
        return;
      seen = generation_;
      frame = frame_;
    }
    try {
      if (due(i, frame->cycle))
        step_timed(i, *frame);
    } catch (...) {
      failures_[i] = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      if (--pending_ == 0)
        done_.notify_one();
    }
  }
}

void LockstepScheduler::step_timed(std::size_t i, const SensorFrame& frame) {
  const auto start = std::chrono::steady_clock::now();
  modules_[i].module->step(frame);
  busy_[i] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double> LockstepScheduler::busy_seconds() const {
  std::lock_guard lock(mutex_);
  return busy_;
}

void LockstepScheduler::run_cycle(const SensorFrame& frame) {
  if (threads_.empty()) {
    for (std::size_t i = 0; i < modules_.size(); ++i) {
      if (due(i, frame.cycle))
        step_timed(i, frame);
    }
  } else {
    {
      std::lock_guard lock(mutex_);
      frame_ = &frame;
      pending_ = modules_.size();
      ++generation_;
    }
    start_.notify_all();
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
    for (auto& f : failures_) {
      if (f)
        std::rethrow_exception(std::exchange(f, nullptr));
    }
  }
  commit_();
}

}  // namespace hycar::controller
