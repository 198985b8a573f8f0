// hycar batch as a process that dies: killed with SIGKILL at any moment and started again, it
// must end with the very runs and summary of a batch that was never interrupted.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "support/paths.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using hycar::test::kHycarExecutable;
using hycar::test::read_file;
using hycar::test::TempDir;

constexpr int kRuns = 6;

void write_long_drive(const fs::path& file) {
  std::ofstream out(file);
  out << hycar::test::paper_robot_in_trinity() << "[run]\ncycles = 3000\n"
      << "[controller]\ntype = trajectory\nwaypoints = 2.23 1.60, 2.23 2.23\n";
  REQUIRE(out.good());
}

// `hycar batch` started in the background, its output in `log`.
pid_t start_batch(const fs::path& scenario, const fs::path& out, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  const std::vector<std::string> args{kHycarExecutable.string(),
                                      "batch",
                                      scenario.string(),
                                      "--runs",
                                      std::to_string(kRuns),
                                      "--jobs",
                                      "2",
                                      "-o",
                                      out.string()};
  std::vector<char*> argv;
  for (const auto& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc =
      ::posix_spawn(&pid, kHycarExecutable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(rc == 0);
  return pid;
}

int finished_runs(const fs::path& out) {
  int n = 0;
  std::error_code ec;
  for (int i = 0; i < kRuns; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "run-%03d", i);
    n += fs::exists(out / name / "metrics.json", ec);
  }
  return n;
}

// Every path under `dir`, relative to it: leftovers of a killed process (a partial run, a
// staging directory, a temporary) would show up here.
std::set<std::string> tree_of(const fs::path& dir) {
  std::set<std::string> paths;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    paths.insert(fs::relative(e.path(), dir).string());
  return paths;
}

}  // namespace

TEST_CASE("a batch killed with SIGKILL and started again loses and duplicates nothing",
          "[cli][batch][kill]") {
  TempDir box;
  const fs::path scenario = box.file("scenario.ini");
  write_long_drive(scenario);
  const fs::path log = box.file("batch.log");

  // The batch as it comes out when nothing interrupts it.
  const auto began = std::chrono::steady_clock::now();
  const pid_t whole = start_batch(scenario, box.file("whole"), log);
  int status = 0;
  REQUIRE(::waitpid(whole, &status, 0) == whole);
  INFO(read_file(log));
  REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  // A run's share of that batch's time (two at a time). The kills come within half of it after a
  // run finishes, so that they land while runs are being written, and never so late that the
  // rest of the batch has finished in the meantime, which on a fast machine a fixed delay let
  // happen (a batch of six 300-cycle runs took 0.4 s).
  const auto whole_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                            std::chrono::steady_clock::now() - began)
                            .count();
  const int run_ms = std::max(2, static_cast<int>(whole_ms * 2 / kRuns));

  // The same batch killed each time one more run has finished, after a delay that moves the kill
  // through the runs' writing, three times; then started once more to finish. A start that sees
  // no run finish within two runs' time is killed anyway: on a machine where starting up takes
  // longer than a run, waiting for a finish let a restart finish the whole batch unkilled.
  const fs::path out = box.file("killed");
  std::mt19937 rng(14);
  std::uniform_int_distribution<int> delay_ms(0, run_ms / 2);
  constexpr int kKills = 3;
  int kills = 0;  // that landed: the process died of the signal
  for (int start = 0; start <= kKills; ++start) {
    const int before = finished_runs(out);
    const pid_t pid = start_batch(scenario, out, log);
    const auto started = std::chrono::steady_clock::now();
    const auto patience = std::chrono::milliseconds(2 * run_ms);
    bool exited = false;
    while (start < kKills && !exited && finished_runs(out) == before &&
           std::chrono::steady_clock::now() - started < patience) {
      exited = ::waitpid(pid, &status, WNOHANG) == pid;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (start < kKills && !exited && finished_runs(out) < kRuns) {
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
      ::kill(pid, SIGKILL);
    }
    if (!exited)
      REQUIRE(::waitpid(pid, &status, 0) == pid);
    if (WIFEXITED(status)) {
      REQUIRE(WEXITSTATUS(status) == 0);
      break;
    }
    REQUIRE((WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL));
    ++kills;
  }
  CHECK(kills >= 2);
  REQUIRE(finished_runs(out) == kRuns);

  // Nothing lost, nothing twice, nothing left over: the same files, and the same bytes in every
  // one but the wall-clock timings.
  CHECK(tree_of(out) == tree_of(box.file("whole")));
  for (const auto& path : tree_of(box.file("whole"))) {
    INFO(path);
    if (fs::is_regular_file(box.file("whole") / path) &&
        fs::path(path).filename() != "timing.json") {
      CHECK(read_file(out / path) == read_file(box.file("whole") / path));
    }
  }
}
