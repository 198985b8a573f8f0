// Sharded batches: `hycar batch --shard K/M`, `hycar merge`, and the GNU parallel recipe
// (tools/batch-parallel.sh) run for real with the built hycar. The merged summary must be byte for
// byte what one `hycar batch` process writes. The scenario is a Table 1 localization run cut down
// to 20 cycles on a 4 cm grid with 100 particles (about 0.4 s a run), so that the batch writes
// REPORT.md and localization.png too.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/core/input_error.h"
#include "hycar/experiment/batch.h"
#include "hycar/experiment/batch_shards.h"
#include "hycar/experiment/experiment_scenario.h"
#include "support/dir_entries.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using hycar::test::read_file;
using hycar::test::shell_quote;

namespace {

using hycar::test::kHycarExecutable;
using hycar::test::kSourceDir;

const std::vector<std::string> kSummaryFiles = {"summary.json", "summary.csv", "REPORT.md",
                                                "localization.png"};

std::string hycar_exe() {
  return shell_quote(kHycarExecutable.string());
}

// A small localization scenario in `dir`; `cycles` tells two versions of it apart.
fs::path write_small_localization(const hycar::test::TempDir& dir, int cycles = 20,
                                  const std::string& name = "small.ini") {
  const fs::path path = dir.file(name);
  std::ofstream(path) << "@include " << (kSourceDir / "config/localization/local.ini").string()
                      << "\n[run]\ncycles = " << cycles
                      << "\n[grid]\nresolution = 0.04\n[localizer]\nparticles = 100\n"
                         "table_headings = 8\n";
  return path;
}

struct Box {
  hycar::test::TempDir dir;
  hycar::test::ShellResult run(const std::string& command) const {
    auto r = hycar::test::run_shell("cd " + shell_quote(dir.path().string()) + " && " + command,
                                    dir.file("log"));
    UNSCOPED_INFO(command << "\n" << r.output);
    return r;
  }
  fs::path operator/(const std::string& name) const { return dir.file(name); }
};

// The batch's summary files in `b` are those of `a`, byte for byte, and they are there.
void check_same_summary(const fs::path& a, const fs::path& b) {
  for (const auto& f : kSummaryFiles) {
    INFO(f);
    const std::string expected = read_file(a / f);
    REQUIRE(!expected.empty());
    CHECK(read_file(b / f) == expected);
  }
}

}  // namespace

TEST_CASE("shard K/M takes the run indices i with i mod M == K-1", "[shard]") {
  using hycar::experiment::Shard;
  const Shard s = Shard::parse("2/3");
  CHECK(s.index == 2);
  CHECK(s.count == 3);
  CHECK(s.name() == "2/3");
  std::vector<int> mine;
  for (int i = 0; i < 10; ++i) {
    if (s.has(i))
      mine.push_back(i);
  }
  CHECK(mine == std::vector<int>{1, 4, 7});
  CHECK(Shard::parse("1/1").has(5));
  for (const char* bad : {"0/2", "3/2", "1/0", "2", "a/b", "1/2/3", "-1/2", "/2", " 1/2"})
    CHECK_THROWS_AS(Shard::parse(bad), hycar::InputError);
}

TEST_CASE("GNU parallel recipe: two shards, merged, give one batch's summary byte for byte",
          "[shard][parallel]") {
  Box box;
  // The recipe needs GNU parallel; tools/install-deps.sh installs it, so its absence is a failure.
  const auto gnu = box.run("parallel --version | grep -q '^GNU parallel'");
  INFO("GNU parallel is missing: tools/install-deps.sh installs Debian's 'parallel'");
  REQUIRE(gnu.exit_code == 0);

  const std::string scenario = shell_quote(write_small_localization(box.dir).string());
  const auto one = box.run(hycar_exe() + " batch " + scenario + " --runs 4 --jobs 2 -o one");
  REQUIRE(one.exit_code == 0);
  const auto sharded = box.run("HYCAR=" + hycar_exe() + " " +
                               shell_quote((kSourceDir / "tools/batch-parallel.sh").string()) +
                               " " + scenario + " --runs 4 --shards 2 -o two");
  REQUIRE(sharded.exit_code == 0);
  CHECK_THAT(sharded.output, Contains("shard 1/2: 2 runs done") &&
                                 Contains("shard 2/2: 2 runs done") && Contains("4 of 4 runs"));
  check_same_summary(box / "one", box / "two");
  CHECK(hycar::test::entries_of(box / "two") ==
        std::set<std::string>{"run-000", "run-001", "run-002", "run-003", "shard-1-of-2.json",
                              "shard-2-of-2.json", "summary.json", "summary.csv", "REPORT.md",
                              "localization.png"});
  // Shard 1 of 2 ran runs 0 and 2, with the batch's seeds.
  const auto record = nlohmann::json::parse(read_file(box / "two/shard-1-of-2.json"));
  CHECK(record["shard_runs"] == nlohmann::json::array({0, 2}));
  CHECK(read_file(box / "two/run-002/seed") == read_file(box / "one/run-002/seed"));
  CHECK(read_file(box / "two/run-002/cycles.csv") == read_file(box / "one/run-002/cycles.csv"));
}

namespace {

using hycar::experiment::ExperimentScenario;
using hycar::experiment::merge_shards;
using hycar::experiment::MergeOptions;
using hycar::experiment::Shard;

// A shard run in this process, as `hycar batch --runs 4 --shard K/M` would.
void shard_in_process(const fs::path& scenario, const std::string& shard, const fs::path& out,
                      std::uint64_t seed = 1, int runs = 4) {
  std::ostringstream log;
  hycar::experiment::run_batch(ExperimentScenario::load(scenario), seed, runs, 2,
                               Shard::parse(shard), out, log);
  INFO(log.str());
}

// The one line merge_shards refuses with; it writes nothing then.
std::string merge_refusal(const std::vector<fs::path>& dirs, const fs::path& out,
                          const MergeOptions& options = {}) {
  try {
    merge_shards(dirs, out, options);
  } catch (const hycar::InputError& e) {
    CHECK_FALSE(fs::exists(out));
    CHECK(hycar::test::count_lines(e.what()) == 1);
    return e.what();
  }
  return "merged";
}

}  // namespace

TEST_CASE("hycar merge joins shard directories and refuses what is not one batch", "[shard]") {
  Box box;
  const fs::path path = write_small_localization(box.dir);
  const std::string scenario = shell_quote(path.string());
  const auto batch = [&](const std::string& args) {
    return box.run(hycar_exe() + " batch " + scenario + " --runs 4 " + args);
  };
  REQUIRE(batch("--jobs 2 -o one").exit_code == 0);
  REQUIRE(batch("--shard 1/2 -o a").exit_code == 0);
  REQUIRE(batch("--shard 2/2 -o b").exit_code == 0);
  // A shard writes its runs and its record, no partial summary.
  CHECK(hycar::test::entries_of(box / "a") ==
        std::set<std::string>{"run-000", "run-002", "shard-1-of-2.json"});

  const auto merged = box.run(hycar_exe() + " merge -o m a b");
  REQUIRE(merged.exit_code == 0);
  CHECK_THAT(merged.output, Contains("4 of 4 runs from 2 shard records (4 brought in), 0 failed"));
  check_same_summary(box / "one", box / "m");
  for (const char* run : {"run-000", "run-001", "run-002", "run-003"}) {
    CHECK(read_file(box / "m" / run / "metrics.json") ==
          read_file(box / "one" / run / "metrics.json"));
  }
  // The output named among the inputs, and a directory named twice, change nothing.
  REQUIRE(box.run(hycar_exe() + " merge -o m a b a m").exit_code == 0);
  check_same_summary(box / "one", box / "m");

  // Runs missing: one line, exit 2, nothing written; with --allow-gaps, the runs there are.
  const auto gap = box.run(hycar_exe() + " merge -o gaps a 2>&1 >/dev/null");
  CHECK(gap.exit_code == 2);
  CHECK(hycar::test::count_lines(gap.output) == 1);
  CHECK_THAT(gap.output, Contains("runs 1, 3 of 4 in none of the directories"));
  CHECK_FALSE(fs::exists(box / "gaps"));
  REQUIRE(box.run(hycar_exe() + " merge --allow-gaps -o gaps a").exit_code == 0);
  const auto summary = nlohmann::json::parse(read_file(box / "gaps/summary.json"));
  CHECK(summary["runs"] == 4);
  CHECK(summary["finished"] == 2);

  // The other refusals, through the library: each is one line and writes nothing.
  const fs::path refused = box / "refused";
  fs::create_directories(box / "empty");
  CHECK_THAT(merge_refusal({box / "a", box / "empty"}, refused), Contains("holds no shard record"));
  CHECK_THAT(merge_refusal({box / "a", box / "nowhere"}, refused), Contains("no such directory"));
  // A shard of the same file edited in between is another scenario's.
  write_small_localization(box.dir, 21);
  shard_in_process(path, "2/2", box / "edited");
  write_small_localization(box.dir, 20);
  CHECK_THAT(merge_refusal({box / "a", box / "edited"}, refused),
             Contains("another scenario") && Contains("[run] cycles: '21' against '20'"));
  // Another base seed, another run count: the records say so.
  shard_in_process(path, "2/2", box / "seeded", 9);
  CHECK_THAT(merge_refusal({box / "a", box / "seeded"}, refused), Contains("base seed 9, not 1"));
  shard_in_process(path, "2/2", box / "three", 1, 3);
  CHECK_THAT(merge_refusal({box / "a", box / "three"}, refused),
             Contains("a batch of 3 runs, not 4"));
  // The same run twice: the same bytes are fine, different ones are refused.
  fs::copy(box / "b/run-001", box / "a/run-001", fs::copy_options::recursive);
  const auto twice = merge_shards({box / "a", box / "b"}, box / "m2");
  CHECK(twice.finished == 4);
  check_same_summary(box / "one", box / "m2");
  std::ofstream(box / "a/run-001/cycles.csv", std::ios::app) << "tampered\n";
  CHECK_THAT(merge_refusal({box / "a", box / "b"}, refused),
             Contains("is run 1 again, but not the same as") && Contains("cycles.csv differs"));
  // A run dropped in from another scenario, or from another seed.
  fs::remove_all(box / "a/run-001");
  fs::copy(box / "edited/run-001", box / "a/run-001", fs::copy_options::recursive);
  CHECK_THAT(merge_refusal({box / "a", box / "b"}, refused),
             Contains("run-001/config.ini: is another scenario's"));
  fs::remove_all(box / "a/run-001");
  fs::copy(box / "seeded/run-001", box / "a/run-001", fs::copy_options::recursive);
  CHECK_THAT(merge_refusal({box / "a", box / "b"}, refused),
             Contains("run-001: has seed 10, but run 1 of a batch with base seed 1 has seed 2"));

  // A shard run again goes on where it stopped: nothing left to run.
  fs::remove_all(box / "a/run-001");
  const auto again = batch("--shard 1/2 -o a");
  CHECK(again.exit_code == 0);
  CHECK_THAT(again.output, Contains("0 runs done, 2 already finished"));
}

TEST_CASE("hycar batch --shard refuses a bad K/M in one line, running nothing", "[shard]") {
  Box box;
  const std::string scenario = shell_quote(write_small_localization(box.dir).string());
  for (const char* bad : {"3/2", "half"}) {
    const auto r = box.run(hycar_exe() + " batch " + scenario + " --runs 4 --shard " +
                           shell_quote(bad) + " -o out 2>&1 >/dev/null");
    CHECK(r.exit_code == 2);
    CHECK(hycar::test::count_lines(r.output) == 1);
    CHECK_THAT(r.output, Contains("--shard") && Contains(bad));
    CHECK_FALSE(fs::exists(box / "out"));
  }
}

TEST_CASE("hycar merge lists the shards' failed runs as hycar batch does, and exits 1", "[shard]") {
  Box box;
  // The plug-in refuses its parameters, so every run fails at its start.
  const fs::path path = box / "failing.ini";
  std::ofstream(path) << hycar::test::paper_robot_in_trinity()
                      << "[grid]\nresolution = 0.04\n[run]\ncycles = 5\n[controller]\ntype = "
                         "plugin\nlibrary = "
                      << HYCAR_PLUGIN_DIR << "/libwall_follower.so\nparameters = distance=abc\n";
  const auto scenario = ExperimentScenario::load(path);
  std::ostringstream log;
  const auto whole = hycar::experiment::run_batch(scenario, 1, 3, 2, box / "one", log);
  CHECK(whole.failed == 3);
  for (const char* shard : {"1/2", "2/2"})
    hycar::experiment::run_batch(scenario, 1, 3, 2, Shard::parse(shard), box / "s", log);
  const auto merged = box.run(hycar_exe() + " merge -o s s");
  CHECK(merged.exit_code == 1);
  CHECK_THAT(merged.output, Contains("0 of 3 runs") && Contains("3 failed"));
  for (const char* f : {"summary.json", "summary.csv"}) {
    INFO(f);
    REQUIRE(!read_file(box / "one" / f).empty());
    CHECK(read_file(box / "s" / f) == read_file(box / "one" / f));
  }
  CHECK(nlohmann::json::parse(read_file(box / "s/summary.json"))["failed"].size() == 3);
}
