#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace hycar::blackboard {

// What a reader gets from a slot: an immutable value, shared with every other reader of the same
// version, and which version it is (0: nothing published yet, and no value). A snapshot stays
// valid however much the writer publishes afterwards.
template <class T>
struct Snapshot {
  std::shared_ptr<const T> value;
  std::uint64_t version = 0;
  std::uint64_t cycle = 0;  // the cycle the writer published it at

  explicit operator bool() const { return value != nullptr; }
  const T& operator*() const { return *value; }
  const T* operator->() const { return value.get(); }
};

// When a published value becomes visible to readers.
enum class Visibility {
  // At the next commit(): in lock-step every module reads what the others published in the
  // previous cycle, whatever the order the threads ran in, so that runs are reproducible.
  AtCommit,
  // At once: for free-running modules on a real robot.
  Immediate,
};

// One typed slot of the blackboard (the paper's shared memory). It has exactly one writer: the
// module that claims it first gets the only Writer, and a second claim is a programming error.
// Readers take snapshots under a short lock; publishing moves the new value in without copying
// it, so a large value (a plan, an overlay) costs one allocation per publication.
template <class T>
class Slot {
 public:
  class Writer {
   public:
    // Publishes a value made at `cycle`; the slot's version goes up by one.
    void publish(T value, std::uint64_t cycle) const {
      slot_->store(std::make_shared<const T>(std::move(value)), cycle);
    }
    const std::string& slot_name() const { return slot_->name_; }

   private:
    friend class Slot;
    explicit Writer(Slot* slot) : slot_(slot) {}
    Slot* slot_;
  };

  explicit Slot(std::string name, Visibility visibility = Visibility::AtCommit)
      : name_(std::move(name)), visibility_(visibility) {}
  Slot(const Slot&) = delete;
  Slot& operator=(const Slot&) = delete;

  const std::string& name() const { return name_; }

  // The one writer; throws std::logic_error naming the slot when it was claimed before.
  Writer claim_writer() {
    std::lock_guard lock(mutex_);
    if (claimed_)
      throw std::logic_error("blackboard slot '" + name_ + "' already has its writer");
    claimed_ = true;
    return Writer(this);
  }

  // The latest visible value.
  Snapshot<T> read() const {
    std::lock_guard lock(mutex_);
    return visible_;
  }

  // Makes the pending publication (if any) visible; a no-op for Visibility::Immediate.
  void commit() {
    std::lock_guard lock(mutex_);
    if (pending_.value)
      visible_ = std::move(pending_);
    pending_ = {};
  }

 private:
  void store(std::shared_ptr<const T> value, std::uint64_t cycle) {
    std::lock_guard lock(mutex_);
    Snapshot<T>& target = visibility_ == Visibility::Immediate ? visible_ : pending_;
    target = {std::move(value), ++published_, cycle};
  }

  std::string name_;
  Visibility visibility_;
  mutable std::mutex mutex_;
  bool claimed_ = false;
  std::uint64_t published_ = 0;
  Snapshot<T> visible_;
  Snapshot<T> pending_;
};

}  // namespace hycar::blackboard
