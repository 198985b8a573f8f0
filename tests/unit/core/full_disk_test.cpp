// The writers' full-disk path in this process, on any machine: a child with RLIMIT_FSIZE fails
// its writes past the limit (EFBIG, with SIGXFSZ ignored) just as a full disk fails them
// (ENOSPC), without mounting anything. The tmpfs version runs hycar itself ([disk] in app/).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <functional>
#include <string>

#include "hycar/core/atomic_file.h"
#include "hycar/core/output_error.h"
#include "hycar/core/staged_outputs.h"
#include "support/dir_entries.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using hycar::test::entries_of;

// Runs `write` in a child whose files may not grow past 4 KiB; true when it threw an
// OutputError whose message holds `needle`.
bool fails_with_output_error(const std::function<void()>& write, const std::string& needle) {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write();
    } catch (const hycar::OutputError& e) {
      ::_exit(std::string(e.what()).find(needle) != std::string::npos ? 0 : 2);
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(4);
  }
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

const std::string kLarge(64 * 1024, 'x');

}  // namespace

TEST_CASE("a write that fails for want of space is an OutputError and leaves no file",
          "[core][disk]") {
  hycar::test::TempDir dir;
  const fs::path target = dir.file("cycles.csv");
  CHECK(fails_with_output_error(
      [&] { hycar::write_atomically(target, [](std::ostream& o) { o << kLarge; }); },
      target.string() + ": cannot write output: write failed: File too large"));
  CHECK(entries_of(dir.path()).empty());
  // What fits is written.
  hycar::write_atomically(target, [](std::ostream& o) { o << "small\n"; });
  CHECK(entries_of(dir.path()) == std::set<std::string>{"cycles.csv"});
}

TEST_CASE("a set of outputs with one too large for the disk leaves none of them", "[core][disk]") {
  hycar::test::TempDir dir;
  CHECK(fails_with_output_error(
      [&] {
        hycar::write_all_or_nothing(dir.path(), [](const fs::path& staging) {
          hycar::write_atomically(staging / "a.txt", [](std::ostream& o) { o << "a\n"; });
          hycar::write_atomically(staging / "b.txt", [](std::ostream& o) { o << kLarge; });
        });
      },
      "write failed: File too large"));
  CHECK(entries_of(dir.path()).empty());
}
