// Where the outputs go failing under hycar run and hycar batch: a full disk, and output
// directories that cannot be written or read. Each is one line on stderr, status 2, and no run
// left half written.
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "support/dir_entries.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using hycar::test::count_lines;
using hycar::test::entries_of;
using hycar::test::kHycarExecutable;
using hycar::test::read_file;
using hycar::test::shell_quote;
using hycar::test::TempDir;

struct Outcome {
  int exit_code = -1;
  std::string err;
};

// `hycar ARGS`, as the user `as` when given (the permission tests need one that permissions
// apply to, which root is not).
Outcome run_hycar(const TempDir& box, const std::string& args, const std::string& as = {}) {
  const std::string prefix =
      as.empty() ? "" : "setpriv --reuid=" + as + " --regid=" + as + " --clear-groups -- ";
  const std::string cmd = prefix + shell_quote(kHycarExecutable.string()) + " " + args + " >" +
                          shell_quote(box.file("stdout").string()) + " 2>" +
                          shell_quote(box.file("stderr").string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  Outcome o;
  if (status != -1 && WIFEXITED(status))
    o.exit_code = WEXITSTATUS(status);
  o.err = read_file(box.file("stderr"));
  return o;
}

fs::path write_short_drive(const TempDir& box) {
  const fs::path file = box.file("scenario.ini");
  std::ofstream out(file);
  out << hycar::test::paper_robot_in_trinity() << "[run]\ncycles = 300\n"
      << "[controller]\ntype = trajectory\nwaypoints = 2.23 1.60, 2.23 2.23\n";
  return file;
}

// A tmpfs of `kib` KiB at `dir`, unmounted at scope exit; mounted() is false where this process
// may not mount (not root, or no CAP_SYS_ADMIN in its container).
class SmallDisk {
 public:
  SmallDisk(const fs::path& dir, int kib) : dir_(dir) {
    fs::create_directories(dir);
    const std::string size = "size=" + std::to_string(kib) + "k";
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, size.c_str()) == 0;
    if (!mounted_)
      why_ = std::strerror(errno);
  }
  ~SmallDisk() {
    if (mounted_)
      ::umount2(dir_.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string why_;
};

void check_one_line(const Outcome& o, const std::string& needle) {
  INFO("stderr: " << o.err);
  CHECK(o.exit_code == 2);
  CHECK(count_lines(o.err) == 1);
  CHECK_THAT(o.err, Contains(needle));
}

// An unprivileged user for the permission tests, and the box made usable by it.
std::string unprivileged(const TempDir& box) {
  if (::geteuid() != 0)
    return {};
  fs::permissions(box.path(), fs::perms::all);
  return "65534";
}

}  // namespace

TEST_CASE("a full disk gives one clear error and leaves no half-written run",
          "[cli][batch][disk]") {
  TempDir box;
  const fs::path scenario = write_short_drive(box);
  // Room for the files a run creates, not for what they hold (its cycles.csv alone is larger).
  const SmallDisk disk(box.file("disk"), 64);
  if (!disk.mounted()) {
    WARN("skipped: cannot mount a tmpfs here (" << disk.why()
                                                << "); the in-process full-disk tests still run");
    return;
  }
  const fs::path run = box.file("disk") / "run";
  const Outcome single =
      run_hycar(box, "run " + shell_quote(scenario.string()) + " -o " + shell_quote(run.string()));
  check_one_line(single, "No space left on device");
  CHECK_THAT(single.err, Contains(run.string()));
  CHECK(entries_of(run).empty());

  const fs::path batch = box.file("disk") / "batch";
  const Outcome many = run_hycar(box, "batch " + shell_quote(scenario.string()) +
                                          " --runs 4 --jobs 2 -o " + shell_quote(batch.string()));
  check_one_line(many, "No space left on device");
  // No run directory, finished or not, and no summary of runs that were never recorded.
  CHECK(entries_of(batch).empty());
  CHECK(entries_of(box.file("disk")) == std::set<std::string>{"batch", "run"});
}

TEST_CASE("an output directory that cannot be written or read is reported in one line",
          "[cli][batch][disk]") {
  TempDir box;
  const fs::path scenario = write_short_drive(box);
  const std::string user = unprivileged(box);
  const std::string quoted = shell_quote(scenario.string());

  const fs::path locked = box.file("locked");
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  check_one_line(run_hycar(box, "run " + quoted + " -o " + shell_quote(locked.string()), user),
                 locked.string());
  check_one_line(
      run_hycar(box, "batch " + quoted + " --runs 2 -o " + shell_quote(locked.string()), user),
      locked.string());
  CHECK(entries_of(locked).empty());

  const fs::path closed = box.file("closed");
  fs::create_directories(closed);
  fs::permissions(closed, fs::perms::none);
  check_one_line(
      run_hycar(box, "batch " + quoted + " --runs 2 -o " + shell_quote(closed.string()), user),
      closed.string());

  // A batch resumed on a finished run it cannot read back would summarise without it.
  const fs::path resumed = box.file("resumed");
  REQUIRE(run_hycar(box, "batch " + quoted + " --runs 2 -o " + shell_quote(resumed.string()), user)
              .exit_code == 0);
  const fs::path metrics = resumed / "run-001" / "metrics.json";
  const std::string summary = read_file(resumed / "summary.json");
  fs::permissions(metrics, fs::perms::none);
  check_one_line(
      run_hycar(box, "batch " + quoted + " --runs 2 -o " + shell_quote(resumed.string()), user),
      metrics.string() + ": cannot read a finished run: Permission denied");
  fs::permissions(metrics, fs::perms::owner_read | fs::perms::owner_write);
  CHECK(read_file(resumed / "summary.json") == summary);
}
