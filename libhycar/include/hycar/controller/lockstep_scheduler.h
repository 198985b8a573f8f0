#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "hycar/controller/module.h"
#include "hycar/controller/scheduler.h"

namespace hycar::controller {

// Runs the controller's modules in lock-step (ARCHITECTURE.md, "Time, threads, determinism"):
// each cycle every module due steps once on the cycle's frame, each in its own thread, reading
// only what was committed at the end of the previous cycle; when all are done, `commit` makes
// this cycle's publications visible. Nothing a module reads depends on which thread ran first,
// so a run's outputs are the same on one core or many. The price is a wake-up and a join per
// cycle (tens of microseconds), and a cycle as slow as its slowest module.
class LockstepScheduler final : public Scheduler {
 public:
  struct Entry {
    Module* module;
    int period = 1;  // steps on cycles that are multiples of it
  };

  // `threaded` false steps the modules in order on the caller's thread: the same outputs.
  LockstepScheduler(std::vector<Entry> modules, std::function<void()> commit, bool threaded);
  ~LockstepScheduler() override;
  LockstepScheduler(const LockstepScheduler&) = delete;
  LockstepScheduler& operator=(const LockstepScheduler&) = delete;

  // One cycle; rethrows the first failure of a module, in module order.
  void run_cycle(const SensorFrame& frame) override;
  // Two clock reads a step.
  std::vector<double> busy_seconds() const override;

 private:
  bool due(std::size_t i, std::uint64_t cycle) const {
    return cycle % static_cast<std::uint64_t>(modules_[i].period) == 0;
  }
  void worker(std::size_t i);
  void step_timed(std::size_t i, const SensorFrame& frame);

  std::vector<Entry> modules_;
  std::function<void()> commit_;
  std::vector<std::thread> threads_;
  std::vector<std::exception_ptr> failures_;
  std::vector<double> busy_;  // each written by its module's thread only, read between cycles

  mutable std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const SensorFrame* frame_ = nullptr;
  std::uint64_t generation_ = 0;
  std::size_t pending_ = 0;
  bool stopping_ = false;
};

}  // namespace hycar::controller
