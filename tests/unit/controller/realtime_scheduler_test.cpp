// The free-running scheduler: modules at their own rates on the newest frame, each frame's
// odometry seen once by each module, failures reported to the host, clean shutdown. Nothing here
// asserts a timing: the waits only give the threads time, with a generous bound against a hang.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hycar/controller/realtime_scheduler.h"

using hycar::SensorFrame;
using hycar::controller::Module;
using hycar::controller::RealtimeScheduler;
using namespace std::chrono_literals;

namespace {

// Sums the odometry of the frames it steps on and checks that each is newer than the last.
class Recorder final : public Module {
 public:
  explicit Recorder(std::chrono::milliseconds work = 0ms) : work_(work) {}
  const char* name() const override { return "recorder"; }
  void step(const SensorFrame& frame) override {
    ++entered_;
    std::this_thread::sleep_for(work_);
    std::lock_guard lock(mutex_);
    in_order_ = in_order_ && (steps_ == 0 || frame.cycle > last_cycle_);
    newest_readings_ = newest_readings_ && frame.readings.size() == 1 &&
                       frame.readings[0].range == static_cast<double>(frame.cycle);
    ++steps_;
    last_cycle_ = frame.cycle;
    dx_ += frame.odometry.dx;
    dy_ += frame.odometry.dy;
    dtheta_ += frame.odometry.dtheta;
  }
  int entered() const { return entered_; }
  int steps() const {
    std::lock_guard lock(mutex_);
    return steps_;
  }
  std::uint64_t last_cycle() const {
    std::lock_guard lock(mutex_);
    return last_cycle_;
  }
  double dx() const {
    std::lock_guard lock(mutex_);
    return dx_;
  }
  bool consistent() const {
    std::lock_guard lock(mutex_);
    return in_order_ && newest_readings_ && dy_ == 0 && dtheta_ == 0;
  }

 private:
  std::chrono::milliseconds work_;
  std::atomic<int> entered_ = 0;
  mutable std::mutex mutex_;
  int steps_ = 0;
  std::uint64_t last_cycle_ = 0;
  double dx_ = 0, dy_ = 0, dtheta_ = 0;
  bool in_order_ = true, newest_readings_ = true;
};

class Thrower final : public Module {
 public:
  const char* name() const override { return "thrower"; }
  void step(const SensorFrame&) override { throw std::runtime_error("thrower failed"); }
};

// Frame `cycle` drives 1/64 m straight on (exact in binary) and reads its cycle number.
SensorFrame straight_frame(std::uint64_t cycle) {
  SensorFrame f;
  f.cycle = cycle;
  f.time = 0.01 * static_cast<double>(cycle);
  f.odometry = {1.0 / 64, 0, 0};
  f.readings = {{0, 0, static_cast<double>(cycle)}};
  return f;
}

// Waits (at most 20 s) for `done`.
template <class F>
bool eventually(F done) {
  const auto until = std::chrono::steady_clock::now() + 20s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until)
      return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

}  // namespace

TEST_CASE("realtime scheduler: each module at its rate sees every frame's odometry once",
          "[controller][realtime]") {
  Recorder fast, slow(5ms), slower;
  constexpr std::uint64_t kFrames = 200;
  {
    RealtimeScheduler scheduler({{&fast, 1000}, {&slow, 100}, {&slower, 5}});
    for (std::uint64_t c = 1; c <= kFrames; ++c) {
      scheduler.run_cycle(straight_frame(c));
      std::this_thread::sleep_for(1ms);
    }
    // The last frame reaches every module at its next step.
    CHECK(eventually([&] {
      return fast.last_cycle() == kFrames && slow.last_cycle() == kFrames &&
             slower.last_cycle() == kFrames;
    }));
    const std::vector<double> busy = scheduler.busy_seconds();
    REQUIRE(busy.size() == 3);
    CHECK(busy[1] > 0);
  }
  for (const Recorder* r : {&fast, &slow, &slower}) {
    CHECK(r->steps() >= 1);
    CHECK(r->consistent());
    CHECK(r->dx() == static_cast<double>(kFrames) / 64);
  }
  // The slowest module cannot have stepped on every frame: it got them folded.
  CHECK(slower.steps() < static_cast<int>(kFrames));
}

TEST_CASE("realtime scheduler: a module waits for a frame it has not seen",
          "[controller][realtime]") {
  Recorder r;
  RealtimeScheduler scheduler({{&r, 1000}});
  std::this_thread::sleep_for(20ms);
  CHECK(r.steps() == 0);
  scheduler.run_cycle(straight_frame(1));
  CHECK(eventually([&] { return r.steps() == 1; }));
  std::this_thread::sleep_for(20ms);
  CHECK(r.steps() == 1);
}

TEST_CASE("realtime scheduler: a module's failure is rethrown to the host, and stays",
          "[controller][realtime]") {
  Recorder r;
  Thrower t;
  RealtimeScheduler scheduler({{&r, 100}, {&t, 100}});
  std::uint64_t c = 0;
  const auto fails = [&] {
    try {
      scheduler.run_cycle(straight_frame(++c));
      return false;
    } catch (const std::runtime_error& e) {
      return std::string(e.what()) == "thrower failed";
    }
  };
  CHECK(eventually(fails));
  CHECK_THROWS_WITH(scheduler.run_cycle(straight_frame(++c)), "thrower failed");
}

TEST_CASE("realtime scheduler: destroyed while its modules step or wait, it stops and joins",
          "[controller][realtime]") {
  Recorder busy(50ms), idle;
  {
    RealtimeScheduler scheduler({{&busy, 100}, {&idle, 0.1}});
    scheduler.run_cycle(straight_frame(1));
    CHECK(eventually([&] { return idle.steps() == 1 && busy.entered() == 1; }));
    scheduler.run_cycle(straight_frame(2));  // idle is not due for ten seconds
  }
  // The step under way finished before the join.
  CHECK(busy.steps() == busy.entered());
  CHECK(busy.steps() >= 1);
  CHECK(idle.steps() == 1);
  { RealtimeScheduler never({{&idle, 10}}); }  // no frame ever came
  CHECK(idle.steps() == 1);
}
