// hycar score-plans end to end: the table, the exit status against --min-pass, --only, -o, a bad
// manifest in one line with exit 2, and --skip-missing's 77 for ctest.
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/blueprints.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;
using hycar::test::count_lines;
using hycar::test::shell_quote;
using hycar::test::TempDir;

namespace {

struct ScoreRun {
  int exit_code = -1;
  std::string out, err;
};

// A plan directory of two of the corpus' plans and one the conversion refuses (two parallel
// walls that enclose nothing), with a manifest: layer0.dxf meets its check, german.dxf is given
// a free-area range it is not in, and the refused plan is unreasonable.
class Corpus {
 public:
  Corpus() {
    fs::create_directories(plans());
    for (const char* f : {"layer0.dxf", "german.dxf"})
      fs::copy_file(hycar::test::kTestPlansDir / f, plans() / f);
    hycar::test::write_two_lines(plans() / "two-lines.dxf");
    write_manifest(R"([
 {"file": "layer0.dxf", "verdict": "yes",
  "check": {"extent_m": [10, 8], "free_area_m2": [60, 76], "min_regions": 3,
            "connected_fraction_min": 0.9,
            "paths": [[{"xy_m": [2.5, 1.0]}, {"xy_m": [5.0, 6.0]}]]}},
 {"file": "german.dxf", "verdict": "yes-with-difficulty",
  "check": {"extent_m": [10, 8], "free_area_m2": [10, 20], "min_regions": 3}},
 {"file": "two-lines.dxf", "verdict": "unreasonable",
  "check": {"extent_m": [5, 1], "free_area_m2": [4, 6]}}
])");
  }

  void write_manifest(const std::string& text) const { std::ofstream(manifest()) << text; }
  fs::path manifest() const { return dir_.file("manifest.json"); }
  fs::path plans() const { return dir_.file("plans"); }
  fs::path file(const std::string& name) const { return dir_.file(name); }

  // hycar score-plans MANIFEST PLANS `extra`, stdout and stderr apart.
  ScoreRun score(const std::string& extra = {}) const { return score_with(manifest(), extra); }
  ScoreRun score_with(const fs::path& manifest, const std::string& extra) const {
    const fs::path out = dir_.file("stdout"), err = dir_.file("stderr");
    const std::string cmd = shell_quote(hycar::test::kHycarExecutable.string()) + " score-plans " +
                            shell_quote(manifest.string()) + " " + shell_quote(plans().string()) +
                            extra + " >" + shell_quote(out.string()) + " 2>" +
                            shell_quote(err.string()) + " </dev/null";
    const int status = std::system(cmd.c_str());
    ScoreRun r;
    if (status != -1 && WIFEXITED(status))
      r.exit_code = WEXITSTATUS(status);
    r.out = hycar::test::read_file(out);
    r.err = hycar::test::read_file(err);
    UNSCOPED_INFO("command: " << cmd << "\nexit " << r.exit_code << "\nstdout:\n"
                              << r.out << "stderr:\n"
                              << r.err);
    return r;
  }

 private:
  TempDir dir_;
};

// The table row of `file`.
std::string row(const std::string& out, const std::string& file) {
  std::size_t at = 0;
  while (at < out.size()) {
    const std::size_t end = out.find('\n', at);
    const std::string line = out.substr(at, end - at);
    if (line.size() > 5 && line.compare(5, file.size() + 1, file + " ") == 0)
      return line;
    if (end == std::string::npos)
      break;
    at = end + 1;
  }
  return "no row for " + file;
}

}  // namespace

TEST_CASE("score-plans: one row per plan and the count that pass", "[cli][score-plans]") {
  Corpus c;
  const ScoreRun r = c.score();
  CHECK(r.exit_code == 1);  // by default every plan must pass
  CHECK_THAT(row(r.out, "layer0.dxf"),
             StartsWith("PASS") && Contains(" yes ") && Contains(" 1/1 "));
  CHECK_THAT(row(r.out, "german.dxf"),
             StartsWith("FAIL") && Contains("yes-with-difficulty") && Contains("(want 10-20)"));
  CHECK_THAT(row(r.out, "two-lines.dxf"), StartsWith("PASS") && Contains("unreasonable") &&
                                              Contains("refused cleanly: ") &&
                                              Contains("free space"));
  CHECK_THAT(r.out, EndsWith("\n2/3 plans pass\n"));
  CHECK(count_lines(r.out) == 5);  // header, three rows, the count
}

TEST_CASE("score-plans: --min-pass sets how many must pass", "[cli][score-plans]") {
  Corpus c;
  CHECK(c.score(" --min-pass 2").exit_code == 0);
  CHECK(c.score(" --min-pass 3").exit_code == 1);
  const ScoreRun over = c.score(" --min-pass 4");
  CHECK(over.exit_code == 2);
  CHECK_THAT(over.err, Contains("--min-pass"));
}

TEST_CASE("score-plans: --only scores the plans named", "[cli][score-plans]") {
  Corpus c;
  const ScoreRun r = c.score(" --only layer0.dxf,two-lines.dxf");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, EndsWith("\n2/2 plans pass\n"));
  CHECK_THAT(row(r.out, "german.dxf"), StartsWith("no row"));
  const ScoreRun unknown = c.score(" --only nowhere.dxf");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Contains("--only") && Contains("nowhere.dxf"));
}

TEST_CASE("score-plans: -o writes each converted plan's maps into a directory of its own",
          "[cli][score-plans]") {
  Corpus c;
  const fs::path work = c.file("work") / "deeper";
  const ScoreRun r = c.score(" --min-pass 2 -o " + shell_quote(work.string()));
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(work / "layer0" / "layer0.topo.json"));
  CHECK(fs::exists(work / "layer0" / "layer0.topo.png"));
  CHECK(fs::exists(work / "german" / "german.gridmap.gz"));
  // A refused plan has no map to write.
  CHECK_FALSE(fs::exists(work / "two-lines"));
}

TEST_CASE("score-plans: a bad manifest key is one line naming it, exit 2", "[cli][score-plans]") {
  Corpus c;
  c.write_manifest(R"([{"file": "layer0.dxf", "verdict": "yes",
                        "check": {"extent_m": [10, 8], "free_area_m2": "lots"}}])");
  const ScoreRun r = c.score();
  CHECK(r.exit_code == 2);
  CHECK(count_lines(r.err) == 1);
  CHECK_THAT(r.err, Contains(c.manifest().string()) && Contains("entry 1 (layer0.dxf)") &&
                        Contains("check.free_area_m2"));
  CHECK(r.out.empty());
}

TEST_CASE("score-plans: a missing manifest is bad input, or skipped with --skip-missing",
          "[cli][score-plans]") {
  Corpus c;
  const fs::path missing = c.file("no-such-dir") / "manifest.json";
  const ScoreRun bad = c.score_with(missing, "");
  CHECK(bad.exit_code == 2);
  CHECK(count_lines(bad.err) == 1);
  CHECK_THAT(bad.err, Contains(missing.string()));

  const ScoreRun skipped = c.score_with(missing, " --skip-missing");
  CHECK(skipped.exit_code == 77);
  CHECK_THAT(skipped.out, Contains("skipped"));
  // With the manifest there, --skip-missing changes nothing.
  CHECK(c.score(" --skip-missing --min-pass 2").exit_code == 0);
}
