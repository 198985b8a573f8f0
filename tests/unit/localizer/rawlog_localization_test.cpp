#include "hycar/localizer/rawlog_localization.h"

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "localizer/rawlog_synthetic.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using hycar::localizer::localize_rawlog;
using hycar::localizer::RawlogJob;
using hycar::test::TempDir;

namespace {

std::vector<std::string> lines_of(const fs::path& p) {
  std::istringstream in(hycar::test::read_file(p));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

// Global localization in the synthetic room, with status thresholds for its 5 cm grid.
RawlogJob job_in(const TempDir& dir) {
  RawlogJob job;
  job.rawlog = dir.file("run.rawlog");
  job.map = dir.file("room.gridmap.gz");
  job.out_dir = dir.file("out");
  job.command = "test";
  job.maps.grid.robot_radius = 0.1;
  job.localizer.init = hycar::localizer::InitMode::Global;
  job.localizer.particles = 4000;
  job.localizer.cluster_radius = 0.2;
  job.localizer.certainty_radius = 0.1;
  job.localizer.grouped_radius = 0.1;
  job.localizer.localized_dispersion = 0.2;
  job.rawlog_options.laser_beams = 30;
  job.seed = 3;
  return job;
}

void write_inputs(const TempDir& dir) {
  const auto world = hycar::test::synthetic_room();
  hycar::test::write_gridmap(dir.file("room.gridmap.gz"), world);
  hycar::test::write_actions_rawlog(dir.file("run.rawlog"), hycar::test::synthetic_room_polygons(),
                                    hycar::test::synthetic_path(), true);
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

TEST_CASE("localize_rawlog localizes a recorded run and writes its outputs",
          "[localizer][rawlog]") {
  TempDir dir;
  write_inputs(dir);
  const RawlogJob job = job_in(dir);
  std::ostringstream warnings;
  const auto outcome = localize_rawlog(job, warnings);
  const auto path = hycar::test::synthetic_path();
  CHECK(warnings.str().empty());
  CHECK(outcome.steps == path.size());
  CHECK(outcome.first_localized_step >= 0);
  CHECK(outcome.localized_steps > path.size() / 2);

  const std::vector<std::string> tum = lines_of(job.out_dir / "trajectory_est.tum");
  REQUIRE(tum.size() == path.size());
  double t = 0, x = 0, y = 0, z = 0, qx = 0, qy = 0, qz = 0, qw = 0;
  std::istringstream last(tum.back());
  REQUIRE(last >> t >> x >> y >> z >> qx >> qy >> qz >> qw);
  CHECK(t == Approx(hycar::test::synthetic_time(path.size() - 1)).margin(1e-5));
  CHECK(std::hypot(x - path.back().x, y - path.back().y) < 0.05);
  CHECK(std::abs(mrpt::math::wrapToPi(2 * std::atan2(qz, qw) - path.back().phi)) < 0.05);

  const std::vector<std::string> csv = lines_of(job.out_dir / "steps.csv");
  REQUIRE(csv.size() == path.size() + 1);
  CHECK(csv[0] ==
        "step,time,est_x,est_y,est_theta,certainty,dispersion_xy,dispersion_theta,grouped,match,"
        "localized,particles,filtered");

  // The effective configuration reads back: every section is known, with the values used.
  const auto config = hycar::config::ConfigFile::load(job.out_dir / "config.ini");
  CHECK(hycar::localizer::LocalizerOptions::schema().load(config).particles == 4000);
  CHECK(hycar::localizer::RawlogOptions::schema().load(config).laser_beams == 30);

  const auto summary = nlohmann::json::parse(hycar::test::read_file(job.out_dir / "summary.json"));
  CHECK(summary["steps"] == path.size());
  CHECK(summary["rawlog_format"] == "actions-sensory-frames");
  CHECK(summary["map_format"] == "gridmap");
  CHECK(summary["map_mismatch_warning"] == false);
  CHECK(summary["oracles"][0]["type"] == "ray_cast");
  CHECK(summary["runtime_s"]["total"].get<double>() > 0);
}

TEST_CASE("localize_rawlog gives the same run for the same seed", "[localizer][rawlog]") {
  TempDir dir;
  write_inputs(dir);
  RawlogJob job = job_in(dir);
  job.localizer.particles = 1000;
  std::ostringstream warnings;
  localize_rawlog(job, warnings);
  const std::string first = hycar::test::read_file(job.out_dir / "steps.csv");
  job.out_dir = dir.file("again");
  localize_rawlog(job, warnings);
  CHECK(hycar::test::read_file(job.out_dir / "steps.csv") == first);
}

TEST_CASE("localize_rawlog warns once and goes on when nothing matches the map",
          "[localizer][rawlog]") {
  TempDir dir;
  write_inputs(dir);
  // A 0.3 m box: every expected range is far shorter than what the laser read in the room.
  hycar::maps::PolygonWithHoles box;
  box.outer = mrpt::math::TPolygon2D(
      std::vector<mrpt::math::TPoint2D>{{0, 0}, {0.3, 0}, {0.3, 0.3}, {0, 0.3}});
  hycar::maps::GridOptions o;
  o.resolution = 0.05;
  o.robot_radius = 0;
  hycar::test::write_gridmap(dir.file("box.gridmap.gz"),
                             hycar::maps::GridMap::rasterize(hycar::maps::PolygonMap({box}), o));
  RawlogJob job = job_in(dir);
  job.map = dir.file("box.gridmap.gz");
  job.maps.grid.robot_radius = 0;
  job.localizer.particles = 200;
  job.rawlog_options.no_match_warning_steps = 10;
  std::ostringstream warnings;
  const auto outcome = localize_rawlog(job, warnings);
  CHECK(outcome.map_mismatch);
  CHECK(outcome.steps == hycar::test::synthetic_path().size());
  const std::string w = warnings.str();
  CHECK_THAT(w, Contains("warning: ") && Contains("run.rawlog") && Contains("box.gridmap.gz") &&
                    Contains("in the first 10 steps"));
  CHECK(std::count(w.begin(), w.end(), '\n') == 1);
  CHECK(fs::exists(job.out_dir / "summary.json"));
}

TEST_CASE("localize_rawlog writes nothing for a rawlog cut short", "[localizer][rawlog]") {
  TempDir dir;
  write_inputs(dir);
  hycar::test::write_actions_rawlog(dir.file("run.rawlog"), hycar::test::synthetic_room_polygons(),
                                    hycar::test::synthetic_path(), false);
  hycar::test::cut_file(dir.file("run.rawlog"), 0.7);
  const RawlogJob job = job_in(dir);
  std::ostringstream warnings;
  CHECK_THROWS_WITH(localize_rawlog(job, warnings), Contains("cut short"));
  CHECK_FALSE(fs::exists(job.out_dir));
}

TEST_CASE("hycar localize: exit 2 and one line for bad input, 0 for a good run",
          "[localizer][rawlog][cli]") {
  TempDir dir;
  write_inputs(dir);
  std::ofstream(dir.file("global.ini")) << "[grid]\nrobot_radius = 0.1\n"
                                           "[localizer]\ninit = global\nparticles = 2000\n"
                                           "cluster_radius = 0.2\n"
                                           "[rawlog]\nlaser_beams = 30\n";
  auto run = [&](const std::string& rawlog, const std::string& map, const fs::path& out) {
    const std::string cmd =
        quote((fs::path(HYCAR_TOOLS_DIR) / "hycar").string()) + " localize --rawlog " +
        quote(dir.file(rawlog).string()) + " --map " + quote(dir.file(map).string()) +
        " --config " + quote(dir.file("global.ini").string()) + " -o " + quote(out.string()) +
        " >" + quote(dir.file("stdout").string()) + " 2>" + quote(dir.file("stderr").string());
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };

  CHECK(run("missing.rawlog", "room.gridmap.gz", dir.file("bad")) == 2);
  const std::string err = hycar::test::read_file(dir.file("stderr"));
  CHECK_THAT(err, Contains("missing.rawlog: no such file"));
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(dir.file("bad")));

  CHECK(run("run.rawlog", "room.png", dir.file("bad")) == 2);
  CHECK_THAT(hycar::test::read_file(dir.file("stderr")), Contains("room.png: unknown map format"));
  CHECK_FALSE(fs::exists(dir.file("bad")));

  CHECK(run("run.rawlog", "room.gridmap.gz", dir.file("good")) == 0);
  CHECK_THAT(hycar::test::read_file(dir.file("stdout")), Contains("41 steps"));
  for (const char* f : {"trajectory_est.tum", "steps.csv", "config.ini", "summary.json"})
    CHECK(fs::exists(dir.file("good") / f));
}
