#include "hycar/experiment/reproduction.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <sstream>

#include "hycar/core/input_error.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using namespace hycar::experiment;

TEST_CASE("reproduce: the plan holds every experiment, and its jobs are hycar commands",
          "[reproduce]") {
  const auto plan = reproduction_plan(false);
  std::map<ExperimentKind, int> batches;
  for (const auto& b : plan) {
    ++batches[b.experiment];
    CHECK(b.runs > 0);
  }
  CHECK(batches[ExperimentKind::Table1] == 8);
  CHECK(batches[ExperimentKind::Navigation] == 5);
  CHECK(batches[ExperimentKind::Planning] == 2);
  for (const auto& b : plan) {
    if (b.experiment == ExperimentKind::Navigation)
      CHECK(b.runs == (b.name() == "office" ? 10 : 100));
    if (b.experiment == ExperimentKind::Table1)
      CHECK(b.runs == 10);
  }
  const auto jobs = reproduction_jobs({}, "out");
  REQUIRE(jobs.size() == plan.size());
  CHECK(jobs.front() ==
        "hycar batch config/localization/local.ini --runs 10 --jobs 2 -o "
        "out/table1/local");
  CHECK(jobs.back().rfind("hycar plan-batch config/planning/office.ini --repeat ", 0) == 0);
  CHECK_THROWS_AS(reproduction_jobs({.quick = true}, "out"), hycar::InputError);
}

TEST_CASE(
    "reproduce --quick: every experiment's report, with paper, measured, target and pass, "
    "a second call resumes and writes the same",
    "[reproduce]") {
  hycar::test::TempDir dir;
  std::ostringstream log;
  const ReproductionOptions quick{.quick = true, .jobs = 2, .videos = true};
  const auto first = reproduce(quick, dir.path(), log);
  CHECK(first.failed_runs == 0);
  CHECK(first.batches == 15);
  CHECK(first.rows > 0);
  CHECK(first.passed + first.failed == first.rows);
  for (const char* f : {"REPORT.md", "report.html", "report.json"})
    REQUIRE(fs::exists(dir.file(f)));

  std::ifstream in(dir.file("report.json"));
  const auto j = nlohmann::json::parse(in);
  CHECK(j.at("quick").get<bool>());
  for (const char* experiment : {"table1", "navigation", "planning"}) {
    const auto& rows = j.at(experiment).at("rows");
    REQUIRE_FALSE(rows.empty());
    for (const auto& row : rows) {
      for (const char* key : {"paper", "measured", "target", "pass"})
        CHECK(row.contains(key));
      // Nothing measured only where no run got there (a global localization cut short).
      CHECK((row.at("measured").is_number() || row.at("measured").is_null()));
      if (row.at("measured").is_null())
        CHECK(row.at("pass").is_null());
    }
  }
  // Table 1: four rows per scenario, the paper's figures on its three.
  const auto& table1 = j.at("table1").at("rows");
  CHECK(table1.size() == 8 * 4);
  std::set<std::string> with_paper;
  for (const auto& row : table1) {
    if (row.at("paper").is_number())
      with_paper.insert(row.at("scenario").get<std::string>());
  }
  CHECK(with_paper == std::set<std::string>{"global", "local", "relocalization"});
  // The office is not in the paper: no paper figures, its own position-error target, and the
  // person walking makes its collisions those the robot caused.
  std::set<std::string> office;
  for (const auto& row : j.at("navigation").at("rows")) {
    if (row.at("scenario") != "office")
      continue;
    office.insert(row.at("figure").get<std::string>());
    CHECK(row.at("paper").is_null());
    if (row.at("figure") == "position error")
      CHECK(row.at("target").at("at_most").get<double>() == Approx(5));
  }
  CHECK(office.count("collisions caused by the robot"));
  CHECK(office.count("certainty"));
  // The page carries its figures; the report links the runs and one video per scenario.
  const std::string html = hycar::test::read_file(dir.file("report.html"));
  CHECK(html.find("src=\"data:image/png;base64,iVBORw0KGgo") != std::string::npos);
  const std::string md = hycar::test::read_file(dir.file("REPORT.md"));
  CHECK(md.find("| local | cycles until correct position found | 0.0 cycles |") !=
        std::string::npos);
  CHECK(md.find("(navigation/static/run-000/run.mp4)") != std::string::npos);
  CHECK(fs::file_size(dir.path() / "navigation" / "static" / "run-000" / "run.mp4") > 0);
  CHECK_FALSE(fs::exists(dir.path() / "navigation" / "static" / "run-001" / "run.mp4"));
  CHECK(fs::exists(dir.path() / "table1" / "global" / "run-001" / "metrics.json"));

  // Resumed: nothing is run again, and the report is the same.
  const auto run0 = dir.path() / "navigation" / "moving" / "run-000" / "metrics.json";
  const auto stamp = fs::last_write_time(run0);
  const std::string json = hycar::test::read_file(dir.file("report.json"));
  const auto again = reproduce(quick, dir.path(), log);
  CHECK(again.rows == first.rows);
  CHECK(fs::last_write_time(run0) == stamp);
  CHECK(hycar::test::read_file(dir.file("report.json")) == json);
  CHECK(hycar::test::read_file(dir.file("REPORT.md")) == md);

  // A full reproduction would mix its runs with these: refused.
  CHECK_THROWS_AS(reproduce({.quick = false}, dir.path(), log), hycar::InputError);
}
