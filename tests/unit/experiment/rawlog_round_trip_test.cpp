// A run recorded as an MRPT rawlog and localized again by `hycar localize`'s pipeline gives back
// the run's own localization: the rawlog carries what the localizer riding along the run read.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"
#include "hycar/localizer/rawlog_localization.h"
#include "simrob3d/rawlog_recorder.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

constexpr int kRunCycles = 150;

// The columns of a CSV file by header name.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  explicit Table(const fs::path& file) {
    std::istringstream in(hycar::test::read_file(file));
    std::string line, cell;
    std::getline(in, line);
    std::istringstream h(line);
    while (std::getline(h, cell, ','))
      header.push_back(cell);
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::istringstream l(line);
      while (std::getline(l, cell, ','))
        row.push_back(cell.empty() ? NAN : std::stod(cell));
      rows.push_back(row);
    }
  }
  double at(std::size_t row, const std::string& column) const {
    const auto it = std::find(header.begin(), header.end(), column);
    REQUIRE(it != header.end());
    return rows.at(row).at(static_cast<std::size_t>(it - header.begin()));
  }
};

}  // namespace

TEST_CASE("localizing a run's rawlog gives back the run's own localization", "[rawlog]") {
  hycar::test::TempDir dir;
  // Table 1's local localization, cut short.
  const fs::path ini = dir.file("local.ini");
  std::ofstream(ini) << "@include "
                     << (hycar::test::kSourceDir / "config/localization/local.ini").string() << "\n"
                     << "[run]\ncycles = " << kRunCycles << "\n";
  const auto sc = hycar::experiment::ExperimentScenario::load(ini);
  const fs::path run = dir.file("run");
  hycar::experiment::run_scenario(sc, 1, run, nullptr, {.rawlog = true});

  hycar::localizer::RawlogJob job;
  job.rawlog = run / "run.rawlog";
  job.map = sc.sim.resolve(sc.sim.world.map);
  job.maps = sc.sim.maps;
  job.localizer = sc.localizer;
  job.sonar_model = sc.sonar_model;
  job.seed = 7;  // not the run's: the filter's own noise differs, the estimate must not
  job.out_dir = dir.file("localize");
  job.command = "test";
  std::ostringstream warnings;
  const auto outcome = hycar::localizer::localize_rawlog(job, warnings);
  CHECK(warnings.str().empty());
  REQUIRE(outcome.steps == static_cast<std::size_t>(kRunCycles));

  const Table cycles(run / "cycles.csv"), steps(job.out_dir / "steps.csv");
  REQUIRE(steps.rows.size() == cycles.rows.size());
  double replay = 0, own = 0;
  int localized = 0;
  for (std::size_t k = 0; k < steps.rows.size(); ++k) {
    CHECK(steps.at(k, "time") ==
          Approx(simrob3d::kRawlogEpoch + cycles.at(k, "time")).epsilon(0).margin(1e-5));
    replay += std::hypot(steps.at(k, "est_x") - cycles.at(k, "true_x"),
                         steps.at(k, "est_y") - cycles.at(k, "true_y"));
    own += cycles.at(k, "err_xy");
    localized += steps.at(k, "localized") > 0 ? 1 : 0;
  }
  replay /= kRunCycles;
  own /= kRunCycles;
  UNSCOPED_INFO("mean position error: replay " << replay << " m, run " << own << " m");
  CHECK(replay < 0.05);
  CHECK(std::abs(replay - own) < 0.02);
  // Started at the true pose, both stay localized once the cloud has gathered.
  CHECK(steps.at(steps.rows.size() - 1, "localized") == 1);
  CHECK(localized > kRunCycles / 2);
}
