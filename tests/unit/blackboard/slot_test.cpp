#include <catch2/catch.hpp>

#include <atomic>
#include <barrier>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hycar/blackboard/slot.h"

using hycar::blackboard::Slot;
using hycar::blackboard::Visibility;

namespace {

// A value whose parts must always agree, so that a torn read would show.
struct Pair {
  std::uint64_t a = 0;
  std::uint64_t b = 0;
};

}  // namespace

TEST_CASE("blackboard slot: one writer, and a second claim is refused", "[blackboard]") {
  Slot<int> slot("pose");
  auto writer = slot.claim_writer();
  CHECK(writer.slot_name() == "pose");
  CHECK_THROWS_WITH(slot.claim_writer(), Catch::Contains("'pose' already has its writer"));
}

TEST_CASE("blackboard slot: nothing before the first publication, then versions count up",
          "[blackboard]") {
  Slot<int> slot("plan", Visibility::Immediate);
  CHECK_FALSE(slot.read());
  CHECK(slot.read().version == 0);
  const auto writer = slot.claim_writer();
  writer.publish(7, 3);
  const auto first = slot.read();
  REQUIRE(first);
  CHECK(*first == 7);
  CHECK(first.version == 1);
  CHECK(first.cycle == 3);
  writer.publish(8, 4);
  CHECK(slot.read().version == 2);
  // The older snapshot is untouched by the newer publication.
  CHECK(*first == 7);
}

TEST_CASE("blackboard slot: in lock-step a publication is seen only after the commit",
          "[blackboard]") {
  Slot<int> slot("command");
  const auto writer = slot.claim_writer();
  writer.publish(1, 0);
  CHECK_FALSE(slot.read());
  slot.commit();
  CHECK(*slot.read() == 1);
  writer.publish(2, 1);
  writer.publish(3, 1);  // the last publication of a cycle wins
  CHECK(*slot.read() == 1);
  slot.commit();
  CHECK(*slot.read() == 3);
  CHECK(slot.read().version == 3);
  slot.commit();  // nothing pending: the value stays
  CHECK(*slot.read() == 3);
}

TEST_CASE("blackboard slot: readers on other threads see whole values in version order",
          "[blackboard][threads]") {
  Slot<Pair> slot("estimate", Visibility::Immediate);
  const auto writer = slot.claim_writer();
  constexpr std::uint64_t kPublications = 20000;
  std::atomic<bool> done{false};
  std::atomic<int> torn{0}, backwards{0};
  std::vector<std::thread> readers;
  for (int r = 0; r < 3; ++r) {
    readers.emplace_back([&] {
      std::uint64_t last = 0;
      while (!done.load()) {
        const auto s = slot.read();
        if (!s)
          continue;
        if (s->a != s.version || s->b != 2 * s.version)
          ++torn;
        if (s.version < last)
          ++backwards;
        last = s.version;
      }
    });
  }
  for (std::uint64_t v = 1; v <= kPublications; ++v)
    writer.publish({v, 2 * v}, v);
  done = true;
  for (auto& t : readers)
    t.join();
  CHECK(torn == 0);
  CHECK(backwards == 0);
  CHECK(slot.read().version == kPublications);
}

TEST_CASE(
    "blackboard slots: two modules in lock-step give the same results whatever the "
    "threads do",
    "[blackboard][threads]") {
  // Each module reads the other's last committed value, publishes its own, and waits at the
  // cycle barrier, whose completion commits both slots: exactly the sequential recurrence.
  constexpr int kCycles = 2000;
  std::vector<std::uint64_t> reference_a, reference_b;
  std::uint64_t ra = 1, rb = 2;
  for (int c = 0; c < kCycles; ++c) {
    const std::uint64_t na = ra * 3 + rb, nb = rb * 5 + ra + 1;
    ra = na % 1000003;
    rb = nb % 1000033;
    reference_a.push_back(ra);
    reference_b.push_back(rb);
  }
  for (int trial = 0; trial < 3; ++trial) {
    Slot<std::uint64_t> a("a"), b("b");
    const auto wa = a.claim_writer(), wb = b.claim_writer();
    wa.publish(1, 0);
    wb.publish(2, 0);
    a.commit();
    b.commit();
    std::vector<std::uint64_t> seen_a, seen_b;
    std::barrier cycle_end(2, [&]() noexcept {
      a.commit();
      b.commit();
      seen_a.push_back(*a.read());
      seen_b.push_back(*b.read());
    });
    std::thread module_a([&] {
      for (int c = 0; c < kCycles; ++c) {
        const std::uint64_t mine = *a.read(), other = *b.read();
        wa.publish((mine * 3 + other) % 1000003, static_cast<std::uint64_t>(c + 1));
        cycle_end.arrive_and_wait();
      }
    });
    std::thread module_b([&] {
      for (int c = 0; c < kCycles; ++c) {
        if (c % 7 == trial)
          std::this_thread::yield();  // a different interleaving each trial
        const std::uint64_t mine = *b.read(), other = *a.read();
        wb.publish((mine * 5 + other + 1) % 1000033, static_cast<std::uint64_t>(c + 1));
        cycle_end.arrive_and_wait();
      }
    });
    module_a.join();
    module_b.join();
    CHECK(seen_a == reference_a);
    CHECK(seen_b == reference_b);
  }
}
