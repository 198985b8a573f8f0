#pragma once

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "hycar/controller/module.h"
#include "hycar/controller/pending_frame.h"
#include "hycar/controller/scheduler.h"

namespace hycar::controller {

// Runs the controller's modules free ([hycar] timing = realtime), for a real robot or a live run:
// each module in its own thread, stepping at most `rate_hz` times a second, each time on the
// newest frame the host has delivered, with the odometry of every frame since its last step
// composed (PendingFrame), and at most once per frame. The blackboard's slots must be
// Visibility::Immediate: what a module publishes, the others see at once.
//
// run_cycle only hands the frame over and returns; the host reads the newest command from the
// blackboard. Nothing is deterministic: which frames a module sees, and what the others had
// published when it read the blackboard, depend on the wall clock and on the machine's load, so
// two runs with the same seed differ.
//
// A module that throws stops; its failure is rethrown by every later run_cycle. The destructor
// stops the threads (a step under way finishes first) and joins them.
class RealtimeScheduler final : public Scheduler {
 public:
  struct Entry {
    Module* module;
    double rate_hz;  // > 0
  };

  explicit RealtimeScheduler(std::vector<Entry> modules);
  ~RealtimeScheduler() override;
  RealtimeScheduler(const RealtimeScheduler&) = delete;
  RealtimeScheduler& operator=(const RealtimeScheduler&) = delete;

  // Hands `frame` to every module; rethrows the first failure of a module, in module order.
  void run_cycle(const SensorFrame& frame) override;
  std::vector<double> busy_seconds() const override;

 private:
  using Clock = std::chrono::steady_clock;

  // One module's thread and what it shares with the host, all under mutex_.
  struct Lane {
    Module* module;
    Clock::duration period;
    PendingFrame pending;
    std::exception_ptr failure;
    double busy = 0;
  };

  void worker(Lane& lane);

  std::vector<Lane> lanes_;
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
};

}  // namespace hycar::controller
