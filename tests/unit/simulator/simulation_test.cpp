#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/core/input_error.h"
#include "hycar/experiment/batch.h"
#include "hycar/experiment/experiment_scenario.h"
#include "simrob3d/scenario.h"
#include "simrob3d/simulation.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

using namespace simrob3d;
using Catch::Matchers::Contains;
using hycar::test::read_file;
namespace fs = std::filesystem;

namespace {

// A scenario on the paper's robot with `extra` appended, written into `dir`.
fs::path scenario_file(const hycar::test::TempDir& dir, const std::string& extra,
                       const std::string& name = "scenario.ini") {
  const fs::path path = dir.file(name);
  std::ofstream(path) << hycar::test::paper_robot_in_trinity() << "[run]\ncycles = 300\n" << extra;
  return path;
}

const std::string kLoop =
    "[controller]\ntype = trajectory\nwaypoints = 2.23 1.60, 2.23 2.23, 1.00 2.23, 1.00 1.13, "
    "2.23 1.13\n";

// The InputError loading `scenario` or running it throws, or "no error".
std::string run_error(const fs::path& scenario) {
  try {
    const Scenario s = Scenario::load(scenario);
    hycar::test::TempDir out;
    Simulation::run(s, 1, out.file("run"));
  } catch (const hycar::InputError& e) {
    return e.what();
  }
  return "no error";
}

// The numbers of each line of a CSV or space-separated file, from line `skip` on.
std::vector<std::vector<double>> rows_of(const fs::path& p, char separator, int skip) {
  std::ifstream in(p);
  std::vector<std::vector<double>> rows;
  std::string line;
  for (int i = 0; std::getline(in, line); ++i) {
    if (i < skip)
      continue;
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, separator))
      row.push_back(field.empty() ? std::nan("") : std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

double yaw_of(const std::vector<double>& tum) {
  return 2 * std::atan2(tum[6], tum[7]);  // qz, qw of a rotation about z
}

double angle_between(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * std::numbers::pi));
}

}  // namespace

TEST_CASE("the shipped scenario loads with the paper's robot", "[simulator][scenario]") {
  const Scenario s = Scenario::load(hycar::test::kSourceDir / "config/trinity-drive.ini");
  CHECK(s.name == "trinity-drive");
  CHECK(s.robot.kinematics == KinematicsModel::Ackermann);
  CHECK(s.sensors().size() == 16);
  CHECK(s.sonar.aperture_deg == 30.0);
  REQUIRE(s.obstacles.size() == 1);
  CHECK(s.obstacles[0].name == "cart");
  CHECK(s.obstacles[0].waypoints.size() == 2);
  // The dump reads back to the same scenario.
  hycar::test::TempDir dir;
  std::ofstream(dir.file("dump.ini")) << [&] {
    std::ostringstream o;
    s.write(o);
    return o.str();
  }();
  const Scenario again = Scenario::load(dir.file("dump.ini"));
  std::ostringstream a, b;
  s.write(a);
  again.write(b);
  CHECK(a.str() == b.str());
}

TEST_CASE("a run writes its directory, and the same seed gives the same bytes",
          "[simulator][run]") {
  hycar::test::TempDir dir;
  const Scenario s = Scenario::load(scenario_file(dir, kLoop));
  const auto m1 = Simulation::run(s, 7, dir.file("a"));
  Simulation::run(s, 7, dir.file("b"));
  Simulation::run(s, 8, dir.file("c"));
  for (const char* f : {"config.ini", "seed", "cycles.csv", "metrics.json", "trajectory_true.tum",
                        "trajectory_odom.tum", "figure.png", "timing.json"}) {
    CHECK(fs::exists(dir.file("a") / f));
  }
  CHECK(read_file(dir.file("a") / "cycles.csv") == read_file(dir.file("b") / "cycles.csv"));
  CHECK(read_file(dir.file("a") / "metrics.json") == read_file(dir.file("b") / "metrics.json"));
  CHECK(read_file(dir.file("a") / "cycles.csv") != read_file(dir.file("c") / "cycles.csv"));
  CHECK(m1.at("collisions") == 0);
  CHECK(m1.at("distance_m") > 2.0);
  CHECK(m1.at("driver_uses_ground_truth") == 1);
  // 300 cycles and a header, 11 fixed columns and 16 sonars.
  const std::string csv = read_file(dir.file("a") / "cycles.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 301);
  const std::string header = csv.substr(0, csv.find('\n'));
  CHECK(std::count(header.begin(), header.end(), ',') == 11 + 16 - 1);
}

TEST_CASE("a run's TUM trajectories are cycles.csv's poses: same stamps, frame and turn sign",
          "[simulator][run]") {
  hycar::test::TempDir dir;
  const Scenario s = Scenario::load(scenario_file(dir, kLoop));
  Simulation::run(s, 7, dir.file("run"));
  // cycle, time, true_x, true_y, true_theta, odom_dx, odom_dy, odom_dtheta, ...
  const auto cycles = rows_of(dir.file("run") / "cycles.csv", ',', 1);
  const auto truth = rows_of(dir.file("run") / "trajectory_true.tum", ' ', 0);
  const auto odom = rows_of(dir.file("run") / "trajectory_odom.tum", ' ', 0);
  REQUIRE(cycles.size() == 300);
  REQUIRE(truth.size() == cycles.size());
  REQUIRE(odom.size() == cycles.size());
  bool turned_left = false;
  // The odometry trajectory starts at the true start and integrates the frames' increments.
  double ox = cycles[0][2], oy = cycles[0][3], ophi = cycles[0][4];
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    const auto& c = cycles[i];
    INFO("cycle " << i);
    REQUIRE(truth[i].size() == 8);
    CHECK(truth[i][0] == Approx(c[1]).margin(1e-6));
    CHECK(odom[i][0] == Approx(c[1]).margin(1e-6));
    CHECK(truth[i][1] == Approx(c[2]).margin(1e-6));
    CHECK(truth[i][2] == Approx(c[3]).margin(1e-6));
    // A planar pose: z = 0 and a unit quaternion about +z whose yaw is the heading, counter-
    // clockwise positive.
    CHECK(truth[i][3] == 0);
    CHECK(truth[i][4] == 0);
    CHECK(truth[i][5] == 0);
    CHECK(truth[i][6] * truth[i][6] + truth[i][7] * truth[i][7] == Approx(1).margin(1e-8));
    CHECK(angle_between(yaw_of(truth[i]), c[4]) < 1e-6);
    if (i > 0 && c[4] > cycles[i - 1][4] + 1e-3 && truth[i][6] > truth[i - 1][6])
      turned_left = true;
    if (i > 0) {
      const double dx = c[5], dy = c[6], dphi = c[7];
      ox += std::cos(ophi) * dx - std::sin(ophi) * dy;
      oy += std::sin(ophi) * dx + std::cos(ophi) * dy;
      ophi += dphi;
    }
    CHECK(odom[i][1] == Approx(ox).margin(1e-4));
    CHECK(odom[i][2] == Approx(oy).margin(1e-4));
    CHECK(angle_between(yaw_of(odom[i]), ophi) < 1e-4);
  }
  // The loop's corners are left turns: the heading and qz grow together.
  CHECK(turned_left);
}

TEST_CASE("a paced run keeps to the wall clock and writes the same bytes", "[simulator][run]") {
  hycar::test::TempDir dir;
  // Six cycles: what follows `pace` in [run] continues that section.
  const auto six = [&](const std::string& pace, const std::string& name) {
    const fs::path path = dir.file(name);
    std::ofstream(path) << hycar::test::paper_robot_in_trinity() << "[run]\ncycles = 6\n"
                        << pace << kLoop;
    return path;
  };
  const Scenario fast = Scenario::load(six("", "fast.ini"));
  const Scenario paced = Scenario::load(six("pace = realtime\n", "paced.ini"));
  CHECK(fast.run.pace == Pace::None);
  REQUIRE(paced.run.pace == Pace::Realtime);
  Simulation::run(fast, 3, dir.file("fast"));
  const auto start = std::chrono::steady_clock::now();
  Simulation::run(paced, 3, dir.file("paced"));
  // The sixth frame, at 0.5 s of simulated time, cannot have come sooner.
  CHECK(std::chrono::steady_clock::now() - start >= std::chrono::milliseconds(500));
  CHECK(read_file(dir.file("paced") / "cycles.csv") == read_file(dir.file("fast") / "cycles.csv"));
  CHECK_THAT(run_error(six("pace = wall\n", "bad.ini")),
             Contains("[run] pace") && Contains("none, realtime"));
}

TEST_CASE("batch runs give the same files whatever the number of jobs", "[simulator][batch]") {
  hycar::test::TempDir dir;
  const auto s = hycar::experiment::ExperimentScenario::load(scenario_file(dir, kLoop));
  std::ostringstream log;
  const auto one = hycar::experiment::run_batch(s, 100, 3, 1, dir.file("one"), log);
  const auto two = hycar::experiment::run_batch(s, 100, 3, 2, dir.file("two"), log);
  CHECK(one.completed == 3);
  CHECK(two.completed == 3);
  for (const char* run : {"run-000", "run-001", "run-002"}) {
    CHECK(read_file(dir.file("one") / run / "cycles.csv") ==
          read_file(dir.file("two") / run / "cycles.csv"));
  }
  CHECK(read_file(dir.file("one") / "summary.csv") == read_file(dir.file("two") / "summary.csv"));
  CHECK(read_file(dir.file("one") / "summary.csv").find("distance_m,") != std::string::npos);
  // Finished runs are not run again.
  const auto again = hycar::experiment::run_batch(s, 100, 3, 2, dir.file("two"), log);
  CHECK(again.completed == 0);
  CHECK(again.skipped == 3);
}

TEST_CASE("a failing run is reported and the others go on", "[simulator][batch]") {
  hycar::test::TempDir dir;
  // The plug-in refuses bad parameters, so every run fails at start; the batch still finishes.
  const auto s = hycar::experiment::ExperimentScenario::load(
      scenario_file(dir, "[controller]\ntype = plugin\nlibrary = " + std::string(HYCAR_PLUGIN_DIR) +
                             "/libwall_follower.so\nparameters = distance=abc\n"));
  std::ostringstream log;
  const auto outcome = hycar::experiment::run_batch(s, 1, 2, 2, dir.file("out"), log);
  CHECK(outcome.failed == 2);
  CHECK_THAT(log.str(), Contains("run 0") && Contains("run 1"));
  CHECK(fs::exists(dir.file("out") / "summary.json"));
}

TEST_CASE("a plug-in controller drives the robot through the C ABI", "[simulator][run]") {
  hycar::test::TempDir dir;
  const Scenario s = Scenario::load(
      scenario_file(dir, "[controller]\ntype = plugin\nlibrary = " + std::string(HYCAR_PLUGIN_DIR) +
                             "/libwall_follower.so\nparameters = distance=0.10 speed=0.1\n"));
  const auto m = Simulation::run(s, 3, dir.file("run"));
  CHECK(m.at("driver_uses_ground_truth") == 0);
  CHECK(m.at("distance_m") > 1.0);
  CHECK(m.at("collisions") == 0);
}

TEST_CASE("bad scenarios are refused by section and key", "[simulator][scenario][bad-input]") {
  hycar::test::TempDir dir;
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[robot]\nwheelbas = 0.1\n", "a.ini")),
             Contains("[robot] wheelbas") && Contains("wheelbase"));
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[robot]\nkinematics = tank\n", "b.ini")),
             Contains("[robot] kinematics") && Contains("tank"));
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[sonar]\nmin_range = 2\n", "c.ini")),
             Contains("[sonar] max_range"));
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[sonar]\nnoise = -1\n", "d.ini")),
             Contains("[sonar] noise"));
  CHECK_THAT(
      run_error(scenario_file(dir, kLoop + "[robot]\nstart_x = 0.5\nstart_y = 1.265\n", "e.ini")),
      Contains("overlaps"));
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[robot]\nstart_x = 9\n", "f.ini")),
             Contains("outside the world"));
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[event.x]\nobstacle = ghost\n", "g.ini")),
             Contains("[event.x] obstacle") && Contains("ghost"));
  CHECK_THAT(run_error(scenario_file(
                 dir, "[controller]\ntype = plugin\nlibrary = /nonexistent/libnone.so\n", "h.ini")),
             Contains("libnone.so"));
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[obstacle.box]\nwaypoints = 1 2 3\n", "i.ini")),
             Contains("[obstacle.box] waypoints"));
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[robto]\n", "j.ini")),
             Contains("[robto]") && Contains("[robot]"));
}

TEST_CASE("a world cut from the committed 3-D model drives like the blueprint",
          "[simulator][run]") {
  hycar::test::TempDir dir;
  const Scenario s = Scenario::load(scenario_file(
      dir, kLoop + "[world]\nmodel = " + (hycar::test::kSourceDir / "maps/trinity.3ds").string() +
               "\n"));
  const auto from_model = Simulation::run(s, 5, dir.file("model"));
  const Scenario d = Scenario::load(scenario_file(dir, kLoop, "dxf.ini"));
  const auto from_dxf = Simulation::run(d, 5, dir.file("dxf"));
  CHECK(from_model.at("collisions") == 0);
  // The model stores single-precision coordinates; the runs agree to well under a millimetre.
  CHECK(from_model.at("distance_m") == Approx(from_dxf.at("distance_m")).margin(1e-3));
}

TEST_CASE("sensors are mounted where the scenario says and read at their rate",
          "[simulator][run]") {
  hycar::test::TempDir dir;
  const Scenario s = Scenario::load(
      scenario_file(dir, kLoop + "[sonar]\nangles_deg = 0, 90, 180, 270\nperiod_cycles = 3\n"));
  const auto sensors = s.sensors();
  REQUIRE(sensors.size() == 4);
  CHECK(sensors[1].theta == Approx(3.14159265358979 / 2));
  Simulation::run(s, 1, dir.file("run"));
  std::ifstream in(dir.file("run") / "cycles.csv");
  std::string header, row0, row1, row2, row3;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  std::getline(in, row2);
  std::getline(in, row3);
  CHECK(std::count(header.begin(), header.end(), ',') == 11 + 4 - 1);
  CHECK(row0.substr(row0.size() - 4) != ",,,,");
  CHECK(row1.substr(row1.size() - 4) == ",,,,");
  CHECK(row2.substr(row2.size() - 4) == ",,,,");
  CHECK(row3.substr(row3.size() - 4) != ",,,,");
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[sonar]\nangles_deg = 0, north\n", "bad.ini")),
             Contains("[sonar] angles_deg") && Contains("north"));
}

TEST_CASE("each sensor can have its own pose on the robot", "[simulator][scenario]") {
  hycar::test::TempDir dir;
  const Scenario s = Scenario::load(scenario_file(
      dir, kLoop + "[sonar]\nposes = 0.04 0.02 0, 0.04 -0.02 -15\n[infrared]\nposes = -0.04 0 180\n"
                   "[laser]\nbeams = 3\nx = 0.03\ntheta_deg = 90\n"));
  const auto sensors = s.sensors();
  REQUIRE(sensors.size() == 4);
  CHECK(sensors[0].kind == SR3_SONAR);
  CHECK(sensors[1].y == Approx(-0.02));
  CHECK(sensors[1].theta == Approx(-15 * 3.14159265358979 / 180));
  CHECK(sensors[2].kind == SR3_INFRARED);
  CHECK(sensors[2].x == Approx(-0.04));
  CHECK(sensors[3].kind == SR3_LASER);
  CHECK(sensors[3].x == Approx(0.03));
  CHECK(sensors[3].id == 3);
  CHECK_THAT(run_error(scenario_file(dir, kLoop + "[sonar]\nposes = 0.04 0.02\n", "bad.ini")),
             Contains("[sonar] poses") && Contains("x y theta_deg"));
}

TEST_CASE("a plug-in controller is handed the run's effective configuration", "[simulator][run]") {
  hycar::test::TempDir dir;
  // The test controller refuses, quoting the first line of what it was given.
  CHECK_THAT(
      run_error(scenario_file(dir, "[controller]\ntype = plugin\nlibrary = " +
                                       std::string(HYCAR_PLUGIN_DIR) + "/libtest_v2_config.so\n")),
      Contains("configuration starts with \"[dxf]\""));
}

TEST_CASE("a relative path is the file's that wrote it, and config.ini names it whole",
          "[simulator][scenario]") {
  // A cell in cells/ names its map from there (../plans/room.dxf); a study in another folder
  // includes it. Neither the study's folder nor the working directory holds plans/.
  hycar::test::TempDir dir;
  fs::create_directories(dir.file("plans"));
  fs::create_directories(dir.file("cells"));
  fs::create_directories(dir.file("study"));
  fs::copy_file(hycar::test::kSourceDir / "maps/trinity.dxf", dir.file("plans/room.dxf"));
  std::ofstream(dir.file("cells/cell.ini"))
      << "@include " << (hycar::test::kSourceDir / "config/defaults/paper-robot.ini").string()
      << "\n[world]\nmap = ../plans/room.dxf\n[controller]\ntype = trajectory\n"
      << "waypoints = 2.23 1.60, 2.23 2.23\n[run]\ncycles = 20\n";
  std::ofstream(dir.file("study/study.ini")) << "@include ../cells/cell.ini\n";
  const Scenario s = Scenario::load(dir.file("study/study.ini"));
  CHECK(fs::equivalent(s.world.map, dir.file("plans/room.dxf")));
  Simulation::run(s, 1, dir.file("run"));
  // The run's own config.ini, in yet another folder, runs again to the same cycles.
  const Scenario again = Scenario::load(dir.file("run/config.ini"));
  CHECK(again.world.map == s.world.map);
  Simulation::run(again, 1, dir.file("rerun"));
  CHECK(read_file(dir.file("run/cycles.csv")) == read_file(dir.file("rerun/cycles.csv")));
}
