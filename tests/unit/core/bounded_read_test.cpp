#include "hycar/core/bounded_read.h"

#include <sys/resource.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <csignal>
#include <new>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "hycar/core/input_error.h"

using Catch::Matchers::Contains;
using hycar::MemoryCap;
using hycar::read_within_memory_cap;

namespace {

const MemoryCap kCap{.mib = 64, .setting = "[test] max_memory_mib"};

// Touches every byte, so that neither the compiler nor a lazy allocator can skip the memory.
std::string allocate_and_sum(std::size_t bytes) {
  std::vector<unsigned char> block(bytes, 1);
  return std::to_string(std::accumulate(block.begin(), block.end(), std::size_t{0}));
}

std::string bounded_read_error(const std::function<std::string()>& read) {
  try {
    read_within_memory_cap("input.bin", kCap, read);
  } catch (const hycar::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("bounded read: the reader's result comes back whole", "[core][bounded]") {
  // Larger than a pipe's buffer, with every byte value, so that a short read or a text-mode
  // conversion would show.
  std::string big(3 * 65536 + 17, '\0');
  for (std::size_t i = 0; i < big.size(); ++i)
    big[i] = static_cast<char>(i * 7);
  CHECK(read_within_memory_cap("input.bin", kCap, [&] { return big; }) == big);
  CHECK(read_within_memory_cap("input.bin", kCap, [] { return std::string(); }).empty());
  // Memory well within the cap is no problem.
  CHECK(read_within_memory_cap("input.bin", kCap, [] { return allocate_and_sum(16 << 20); }) ==
        std::to_string(16 << 20));
}

TEST_CASE("bounded read: past the cap the input is refused in one line naming the setting",
          "[core][bounded]") {
  rlimit before{};
  REQUIRE(::getrlimit(RLIMIT_AS, &before) == 0);
  const std::string e = bounded_read_error([] { return allocate_and_sum(std::size_t{96} << 20); });
  CHECK(e ==
        "input.bin: reading it needs more than the memory cap of 64 MiB set by [test] "
        "max_memory_mib");
  // A reader that catches the failed allocation and blames the file is still over the cap.
  const std::string swallowed = bounded_read_error([]() -> std::string {
    try {
      return allocate_and_sum(std::size_t{1} << 40);
    } catch (const std::bad_alloc&) {
      throw hycar::InputError({.file = "input.bin"}, "corrupt");
    }
  });
  CHECK_THAT(swallowed, Contains("needs more than the memory cap of 64 MiB"));
  // The cap was the child's: this process can still take more than it.
  rlimit after{};
  REQUIRE(::getrlimit(RLIMIT_AS, &after) == 0);
  CHECK(after.rlim_cur == before.rlim_cur);
  CHECK(allocate_and_sum(std::size_t{96} << 20) == std::to_string(std::size_t{96} << 20));
}

TEST_CASE("bounded read: the reader's errors and crashes come back as errors", "[core][bounded]") {
  try {
    read_within_memory_cap("input.bin", kCap, []() -> std::string {
      throw hycar::InputError({.file = "a.ini", .section = "s", .key = "k", .line = 3}, "bad");
    });
    FAIL("no error");
  } catch (const hycar::InputError& e) {
    CHECK(std::string(e.what()) == "a.ini:3: [s] k: bad");
    CHECK(e.where().key == "k");
    CHECK(e.problem() == "bad");
  }
  CHECK_THROWS_WITH(
      read_within_memory_cap("input.bin", kCap,
                             []() -> std::string { throw std::logic_error("internal"); }),
      "internal");
  const std::string crashed = bounded_read_error([]() -> std::string {
    std::raise(SIGSEGV);
    return "unreachable";
  });
  CHECK_THAT(crashed, Contains("input.bin: cannot be read: its reader was killed by signal " +
                               std::to_string(SIGSEGV)));
}

TEST_CASE("bounded read: an error whose text is not UTF-8 comes back, and the child never returns",
          "[core][bounded]") {
  const pid_t caller = ::getpid();
  const std::string e = bounded_read_error([]() -> std::string {
    throw hycar::InputError({.file = "input.bin"}, std::string("bad byte \xF0 in the header"));
  });
  // Before, the child's report of it threw, and the child went on running the tests.
  REQUIRE(::getpid() == caller);
  CHECK_THAT(e, Contains("input.bin") && Contains("bad byte") && Contains("in the header"));
}
