#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "simrob3d/rawlog_recorder.h"
#include "simrob3d/scenario.h"
#include "simrob3d/simulation.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

using namespace simrob3d;
namespace fs = std::filesystem;

namespace {

constexpr int kCycles = 40;

// The paper's robot driven up the arena's right hallway for kCycles, with `run_keys` added to
// [run] and `extra` appended.
Scenario scenario(const hycar::test::TempDir& dir, const std::string& extra = {},
                  const std::string& run_keys = {}) {
  const fs::path path = dir.file("scenario.ini");
  std::ofstream(path) << hycar::test::paper_robot_in_trinity() << "[run]\ncycles = " << kCycles
                      << "\n"
                      << run_keys
                      << "[controller]\ntype = trajectory\nwaypoints = 2.23 1.60, 2.23 2.23\n"
                      << extra;
  return Scenario::load(path);
}

fs::path run_with_rawlog(const Scenario& sc, const fs::path& dir) {
  RunHooks hooks;
  hooks.rawlog = true;
  Simulation::run(sc, 1, dir, nullptr, hooks);
  return dir;
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& file) {
  std::istringstream in(hycar::test::read_file(file));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ','))
      cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::vector<mrpt::serialization::CSerializable::Ptr> objects_of(const fs::path& rawlog) {
  mrpt::io::CFileGZInputStream stream(rawlog.string());
  auto archive = mrpt::serialization::archiveFrom(stream);
  std::vector<mrpt::serialization::CSerializable::Ptr> objects;
  for (;;) {
    mrpt::serialization::CSerializable::Ptr o;
    try {
      archive >> o;
    } catch (const mrpt::serialization::CExceptionEOF&) {
      break;
    }
    objects.push_back(o);
  }
  return objects;
}

}  // namespace

TEST_CASE("a run's rawlog holds an odometry action and a sensory frame per cycle, as MRPT reads it",
          "[simulator][rawlog]") {
  hycar::test::TempDir dir;
  const Scenario sc = scenario(dir);
  const fs::path run = run_with_rawlog(sc, dir.file("run"));
  const auto rows = csv_rows(run / "cycles.csv");
  const auto objects = objects_of(run / "run.rawlog");
  const auto sensors = sc.sensors();
  REQUIRE(rows.size() == kCycles);
  REQUIRE(objects.size() == 2 * kCycles);
  for (int k = 0; k < kCycles; ++k) {
    INFO("cycle " << k);
    const auto& row = rows[static_cast<std::size_t>(k)];
    const double time = std::stod(row[1]);
    auto actions = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(objects[2 * k]);
    REQUIRE(actions);
    const auto move = actions->getBestMovementEstimation();
    REQUIRE(move);
    const auto increment = move->poseChange->getMeanVal();
    CHECK(increment.x() == Approx(std::stod(row[5])).margin(1e-6));
    CHECK(increment.y() == Approx(std::stod(row[6])).margin(1e-6));
    CHECK(increment.phi() == Approx(std::stod(row[7])).margin(1e-6));

    auto frame = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(objects[2 * k + 1]);
    REQUIRE(frame);
    REQUIRE(frame->size() == 1);  // the 16 sonars share one cone
    auto sonars = frame->getObservationByClass<mrpt::obs::CObservationRange>();
    REQUIRE(sonars);
    CHECK(sonars->sensorLabel == "SONAR");
    CHECK(mrpt::Clock::toDouble(sonars->timestamp) ==
          Approx(kRawlogEpoch + time).epsilon(0).margin(1e-5));
    CHECK(sonars->sensorConeApperture == Approx(30 * M_PI / 180));
    CHECK(sonars->minSensorDistance == Approx(0.01));
    CHECK(sonars->maxSensorDistance == Approx(1.0));
    REQUIRE(sonars->sensedData.size() == sensors.size());
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      const auto& m = sonars->sensedData[i];
      CHECK(m.sensorID == sensors[i].id);
      CHECK(m.sensorPose.x == Approx(sensors[i].x));
      CHECK(m.sensorPose.y == Approx(sensors[i].y));
      // MRPT keeps yaw in (-pi, pi].
      CHECK(std::remainder(m.sensorPose.yaw - sensors[i].theta, 2 * M_PI) ==
            Approx(0).margin(1e-9));
      // cycles.csv keeps 5 decimals.
      CHECK(m.sensedDistance == Approx(std::stod(row[11 + i])).margin(1e-5));
    }
  }
}

TEST_CASE("a run's ground truth lies beside its rawlog, one 'time x y phi' line per frame",
          "[simulator][rawlog]") {
  hycar::test::TempDir dir;
  const fs::path run = run_with_rawlog(scenario(dir), dir.file("run"));
  const auto rows = csv_rows(run / "cycles.csv");
  std::istringstream in(hycar::test::read_file(run / "run_groundtruth.txt"));
  std::string line;
  std::getline(in, line);
  CHECK(line.rfind("% time x y phi", 0) == 0);  // a comment for MRPT's text matrices
  std::size_t n = 0;
  for (double t, x, y, phi; in >> t >> x >> y >> phi; ++n) {
    REQUIRE(n < rows.size());
    CHECK(t == Approx(kRawlogEpoch + std::stod(rows[n][1])).epsilon(0).margin(1e-5));
    CHECK(x == Approx(std::stod(rows[n][2])).margin(1e-6));
    CHECK(y == Approx(std::stod(rows[n][3])).margin(1e-6));
    CHECK(phi == Approx(std::stod(rows[n][4])).margin(1e-6));
  }
  CHECK(n == rows.size());
}

TEST_CASE("a laser goes into the rawlog as a scan, beams without an echo marked invalid",
          "[simulator][rawlog]") {
  hycar::test::TempDir dir;
  const Scenario sc = scenario(dir,
                               "[sonar]\ncount = 0\n[laser]\nbeams = 9\naperture_deg = 180\n"
                               "max_range = 0.6\nperiod_cycles = 2\nx = 0.02\n");
  const fs::path run = run_with_rawlog(sc, dir.file("run"));
  const auto rows = csv_rows(run / "cycles.csv");
  const auto objects = objects_of(run / "run.rawlog");
  REQUIRE(objects.size() == 2 * kCycles);
  int invalid = 0;
  for (int k = 0; k < kCycles; ++k) {
    INFO("cycle " << k);
    auto frame = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(objects[2 * k + 1]);
    REQUIRE(frame);
    // The laser reads every other cycle; the frames between hold nothing.
    REQUIRE(frame->size() == (k % 2 == 0 ? 1u : 0u));
    if (k % 2 != 0)
      continue;
    auto scan = frame->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    REQUIRE(scan);
    CHECK(scan->sensorLabel == "LASER");
    REQUIRE(scan->getScanSize() == 9);
    CHECK(scan->aperture == Approx(M_PI));
    CHECK(scan->maxRange == Approx(0.6));
    CHECK(scan->sensorPose.x() == Approx(0.02));
    CHECK(scan->getScanAngle(0) == Approx(-M_PI / 2));
    CHECK(scan->getScanAngle(8) == Approx(M_PI / 2));
    for (std::size_t b = 0; b < 9; ++b) {
      const double r = std::stod(rows[static_cast<std::size_t>(k)][11 + b]);
      CHECK(scan->getScanRange(b) == Approx(r).margin(1e-5));
      CHECK(scan->getScanRangeValidity(b) == (r < 0.6));
      invalid += scan->getScanRangeValidity(b) ? 0 : 1;
    }
  }
  CHECK(invalid > 0);  // the arena's far walls are out of a 0.6 m laser's reach somewhere
}

TEST_CASE("asking for a rawlog adds two files and changes no other byte of the run",
          "[simulator][rawlog]") {
  hycar::test::TempDir dir;
  const Scenario sc = scenario(dir);
  Simulation::run(sc, 3, dir.file("plain"));
  RunHooks hooks;
  hooks.rawlog = true;
  Simulation::run(sc, 3, dir.file("rawlog"), nullptr, hooks);
  std::vector<std::string> plain, with;
  for (const auto& e : fs::directory_iterator(dir.file("plain")))
    plain.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(dir.file("rawlog")))
    with.push_back(e.path().filename().string());
  std::sort(plain.begin(), plain.end());
  std::sort(with.begin(), with.end());
  std::vector<std::string> expected = plain;
  expected.push_back("run.rawlog");
  expected.push_back("run_groundtruth.txt");
  std::sort(expected.begin(), expected.end());
  CHECK(with == expected);
  for (const std::string& name : plain) {
    if (name == "timing.json")  // wall-clock time
      continue;
    INFO(name);
    CHECK(hycar::test::read_file(dir.file("plain") / name) ==
          hycar::test::read_file(dir.file("rawlog") / name));
  }
  // [run] rawlog = true asks for the same recording from the scenario.
  hycar::test::TempDir other;
  const Scenario keyed = scenario(other, {}, "rawlog = true\n");
  Simulation::run(keyed, 3, other.file("run"));
  CHECK(hycar::test::read_file(other.file("run") / "run.rawlog") ==
        hycar::test::read_file(dir.file("rawlog") / "run.rawlog"));
}

TEST_CASE("MRPT's rawlog-edit reads a run's rawlog and counts its observations",
          "[simulator][rawlog]") {
  hycar::test::TempDir dir;
  // Sonars every cycle, a laser every other one.
  const fs::path run = run_with_rawlog(
      scenario(dir, "[laser]\nbeams = 31\naperture_deg = 180\nmax_range = 2\nperiod_cycles = 2\n"),
      dir.file("run"));
  // Part of Debian's mrpt-apps (tools/install-deps.sh installs it): when it is missing the
  // shell's 127 fails the test.
  const std::string cmd = "rawlog-edit --info -i '" + (run / "run.rawlog").string() + "' >'" +
                          dir.file("info").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string info = hycar::test::read_file(dir.file("info"));
  INFO(info);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  const auto has = [&info](const std::string& pattern) {
    return std::regex_search(info, std::regex(pattern));
  };
  CHECK(has("Overall number of objects\\s*:\\s*" + std::to_string(2 * kCycles) + "\\b"));
  CHECK(has("Actions/SensoryFrame format\\s*:\\s*Yes"));
  CHECK(has("All sensor labels\\s*:\\s*LASER, SONAR"));
  // Label / occurrences / rate (Hz) / duration (s): 40 cycles of 0.1 s.
  CHECK(has("SONAR\\s*/\\s*" + std::to_string(kCycles) + "\\s*/\\s*10\\.000\\s*/\\s*3\\.900"));
  CHECK(has("LASER\\s*/\\s*" + std::to_string(kCycles / 2) + "\\s*/\\s*5\\.\\d+\\s*/\\s*3\\.800"));
  // The first frame at simulated time 0, on the rawlog's epoch.
  CHECK(has("Earliest timestamp\\s*:\\s*946684800\\.125000"));
}
