#include "hycar/localizer/rawlog_reader.h"

#include <catch2/catch.hpp>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationRange.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "hycar/core/input_error.h"
#include "localizer/rawlog_synthetic.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

using Catch::Matchers::Contains;
using hycar::InputError;
using hycar::localizer::RawlogOptions;
using hycar::localizer::read_rawlog;
using hycar::localizer::RecordedRun;
using hycar::test::TempDir;

namespace {

std::string rawlog_error(const std::filesystem::path& file, const RawlogOptions& options = {}) {
  try {
    read_rawlog(file, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// The odometry increments the synthetic path implies, in the previous robot frame.
void check_odometry(const RecordedRun& run, const std::vector<mrpt::math::TPose2D>& path) {
  REQUIRE(run.steps.size() == path.size());
  for (std::size_t k = 1; k < path.size(); ++k) {
    const mrpt::poses::CPose2D d =
        mrpt::poses::CPose2D(path[k]) - mrpt::poses::CPose2D(path[k - 1]);
    CHECK(run.steps[k].odometry.dx == Approx(d.x()).margin(1e-6));
    CHECK(run.steps[k].odometry.dy == Approx(d.y()).margin(1e-6));
    CHECK(run.steps[k].odometry.dtheta == Approx(d.phi()).margin(1e-6));
  }
}

}  // namespace

TEST_CASE("read_rawlog takes an actions-sensory frames log", "[localizer][rawlog]") {
  TempDir dir;
  const auto path = hycar::test::synthetic_path();
  hycar::test::write_actions_rawlog(dir.file("run.rawlog"), hycar::test::synthetic_room_polygons(),
                                    path, true);

  RawlogOptions options;
  options.laser_beams = 19;
  const RecordedRun run = read_rawlog(dir.file("run.rawlog"), options);
  CHECK(run.format == "actions-sensory-frames");
  CHECK(run.entries == 2 * path.size());
  CHECK(run.odometry_entries == path.size());
  check_odometry(run, path);

  // 19 beams spread over the 181: every tenth, both ends included, at the laser's pose.
  REQUIRE(run.mounts.size() == 19);
  REQUIRE(run.sensors.size() == 1);
  CHECK(run.sensors[0].kind == "laser");
  CHECK(run.sensors[0].mounts == 19);
  for (std::size_t i = 0; i < run.mounts.size(); ++i) {
    CHECK(run.mounts[i].id == static_cast<int>(i));
    CHECK(run.mounts[i].x == Approx(0.1));
    CHECK(run.mounts[i].aperture == 0);
    CHECK(run.mounts[i].max_range == Approx(hycar::test::kScanRange));
    CHECK(run.mounts[i].theta ==
          Approx(-std::numbers::pi / 2 + static_cast<double>(i) * std::numbers::pi / 18)
              .margin(1e-6));
  }
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    CHECK(run.steps[k].time == Approx(hycar::test::synthetic_time(k)).margin(1e-5));
    CHECK(run.steps[k].entry == 2 * k + 1);
  }
}

TEST_CASE("read_rawlog takes an observations-only log, odometry from differences",
          "[localizer][rawlog]") {
  TempDir dir;
  const auto path = hycar::test::synthetic_path();
  hycar::test::write_observations_rawlog(dir.file("obs.rawlog"),
                                         hycar::test::synthetic_room_polygons(), path);
  const RecordedRun run = read_rawlog(dir.file("obs.rawlog"), {});
  CHECK(run.format == "observations");
  CHECK(run.odometry_entries == path.size());
  // The first odometry reading has nothing before it: the first step does not move.
  CHECK(run.steps.front().odometry.dx == 0);
  check_odometry(run, path);
  CHECK(run.mounts.size() == 45);
}

TEST_CASE("read_rawlog skips invalid laser beams or reads them as max range",
          "[localizer][rawlog]") {
  TempDir dir;
  const auto path = hycar::test::synthetic_path();
  hycar::test::write_actions_rawlog(dir.file("run.rawlog"), hycar::test::synthetic_room_polygons(),
                                    path, false);
  RawlogOptions options;
  options.laser_beams = 90;
  const RecordedRun skipped = read_rawlog(dir.file("run.rawlog"), options);
  options.invalid_beams = hycar::localizer::InvalidBeams::Max;
  const RecordedRun maxed = read_rawlog(dir.file("run.rawlog"), options);
  // Beams longer than the 5 m range see nothing in the 6 m room and are invalid.
  REQUIRE(skipped.invalid_beams > 0);
  CHECK(maxed.invalid_beams == skipped.invalid_beams);
  std::size_t taken = 0, max_readings = 0;
  for (std::size_t k = 0; k < skipped.steps.size(); ++k) {
    taken += skipped.steps[k].readings.size();
    CHECK(maxed.steps[k].readings.size() == 90);
    for (const auto& r : maxed.steps[k].readings)
      max_readings += r.range == hycar::test::kScanRange ? 1 : 0;
  }
  CHECK(taken + skipped.invalid_beams == 90 * skipped.steps.size());
  CHECK(max_readings == maxed.invalid_beams);
}

TEST_CASE("read_rawlog makes one mount per sonar, no echo reading max range",
          "[localizer][rawlog]") {
  TempDir dir;
  {
    mrpt::io::CFileGZOutputStream stream(dir.file("sonar.rawlog").string());
    auto out = mrpt::serialization::archiveFrom(stream);
    for (int k = 0; k < 3; ++k) {
      mrpt::obs::CObservationOdometry odometry;
      odometry.odometry = mrpt::poses::CPose2D(0.1 * k, 0, 0);
      out << odometry;
      mrpt::obs::CObservationRange sonar;
      sonar.sensorLabel = "SONARS";
      sonar.minSensorDistance = 0.05f;
      sonar.maxSensorDistance = 3.0f;
      sonar.sensorConeApperture = static_cast<float>(std::numbers::pi / 9);
      for (int id = 0; id < 2; ++id) {
        mrpt::obs::CObservationRange::TMeasurement m;
        m.sensorID = static_cast<std::uint16_t>(id);
        m.sensorPose =
            mrpt::math::TPose3D(0.1, id == 0 ? 0.05 : -0.05, 0, id == 0 ? 0.5 : -0.5, 0, 0);
        m.sensedDistance = id == 0 ? 1.25f : 0.0f;
        sonar.sensedData.push_back(m);
      }
      out << sonar;
    }
  }
  const RecordedRun run = read_rawlog(dir.file("sonar.rawlog"), {});
  REQUIRE(run.mounts.size() == 2);
  CHECK(run.sensors.size() == 1);
  CHECK(run.sensors[0].kind == "sonar");
  CHECK(run.mounts[0].theta == Approx(0.5));
  CHECK(run.mounts[1].y == Approx(-0.05));
  CHECK(run.mounts[0].aperture == Approx(std::numbers::pi / 9));
  CHECK(run.mounts[0].min_range == Approx(0.05));
  CHECK(run.mounts[0].max_range == Approx(3.0));
  REQUIRE(run.steps.size() == 3);
  CHECK(run.steps[2].odometry.dx == Approx(0.1));
  REQUIRE(run.steps[1].readings.size() == 2);
  CHECK(run.steps[1].readings[0].range == Approx(1.25));
  CHECK(run.steps[1].readings[1].range == Approx(3.0));
}

TEST_CASE("read_rawlog names the file and the entry of bad input", "[localizer][rawlog]") {
  TempDir dir;
  const auto path = hycar::test::synthetic_path();

  SECTION("missing") {
    CHECK_THAT(rawlog_error(dir.file("none.rawlog")),
               Contains("none.rawlog") && Contains("no such file"));
  }
  SECTION("not a rawlog") {
    std::ofstream(dir.file("text.rawlog")) << "hello, this is not a rawlog\n";
    CHECK_THAT(rawlog_error(dir.file("text.rawlog")),
               Contains("text.rawlog: entry 0") && Contains("not an MRPT rawlog"));
  }
  SECTION("empty") {
    std::ofstream(dir.file("empty.rawlog")).flush();
    CHECK_THAT(rawlog_error(dir.file("empty.rawlog")),
               Contains("empty.rawlog: the rawlog is empty"));
  }
  SECTION("cut short") {
    hycar::test::write_actions_rawlog(dir.file("cut.rawlog"),
                                      hycar::test::synthetic_room_polygons(), path, false);
    hycar::test::cut_file(dir.file("cut.rawlog"), 0.6);
    const std::string e = rawlog_error(dir.file("cut.rawlog"));
    CHECK_THAT(e, Contains("cut.rawlog: entry ") && Contains("cut short or corrupt") &&
                      Contains("complete steps") && Contains("nothing was localized"));
    CHECK(e.find('\n') == std::string::npos);
  }
  SECTION("a gzip file cut short") {
    hycar::test::write_actions_rawlog(dir.file("cut.rawlog.gz"),
                                      hycar::test::synthetic_room_polygons(), path, true);
    hycar::test::cut_file(dir.file("cut.rawlog.gz"), 0.5);
    CHECK_THAT(rawlog_error(dir.file("cut.rawlog.gz")), Contains("cut short or corrupt"));
  }
  SECTION("no range observation") {
    {
      mrpt::io::CFileGZOutputStream stream(dir.file("odo.rawlog").string());
      auto out = mrpt::serialization::archiveFrom(stream);
      for (int k = 0; k < 3; ++k) {
        mrpt::obs::CObservationOdometry odometry;
        odometry.odometry = mrpt::poses::CPose2D(0.1 * k, 0, 0);
        out << odometry;
        mrpt::obs::CObservationComment comment;
        comment.text = "no scans here";
        out << comment;
      }
    }
    CHECK_THAT(rawlog_error(dir.file("odo.rawlog")),
               Contains("odo.rawlog: no range observation") && Contains("6 entries"));
  }
  SECTION("no odometry") {
    {
      const hycar::test::ExactRayCaster oracle(hycar::test::synthetic_room_polygons());
      mrpt::io::CFileGZOutputStream stream(dir.file("scans.rawlog").string());
      auto out = mrpt::serialization::archiveFrom(stream);
      for (std::size_t k = 0; k < 3; ++k)
        out << *hycar::test::synthetic_scan(oracle, path[k], hycar::test::synthetic_time(k));
    }
    CHECK_THAT(rawlog_error(dir.file("scans.rawlog")), Contains("scans.rawlog: no odometry"));
  }
  SECTION("a sonar cone too wide") {
    {
      mrpt::io::CFileGZOutputStream stream(dir.file("wide.rawlog").string());
      auto out = mrpt::serialization::archiveFrom(stream);
      mrpt::obs::CObservationRange sonar;
      sonar.sensorLabel = "WIDE";
      sonar.sensorConeApperture = static_cast<float>(std::numbers::pi);
      sonar.sensedData.emplace_back();
      out << sonar;
    }
    CHECK_THAT(rawlog_error(dir.file("wide.rawlog")),
               Contains("wide.rawlog: entry 0") && Contains("sonar 'WIDE' sensor 0"));
  }
}

TEST_CASE("read_rawlog turns the beams of a laser mounted upside down", "[localizer][rawlog]") {
  TempDir dir;
  {
    mrpt::io::CFileGZOutputStream stream(dir.file("flipped.rawlog").string());
    auto out = mrpt::serialization::archiveFrom(stream);
    mrpt::obs::CObservationOdometry odometry;
    out << odometry;
    mrpt::obs::CObservation2DRangeScan scan;
    scan.aperture = static_cast<float>(std::numbers::pi);
    scan.sensorPose = mrpt::poses::CPose3D(0.2, 0, 0.3, 0, 0, std::numbers::pi);
    scan.resizeScan(3);
    for (std::size_t i = 0; i < 3; ++i) {
      scan.setScanRange(i, 1.0f);
      scan.setScanRangeValidity(i, true);
    }
    out << scan;
  }
  const RecordedRun run = read_rawlog(dir.file("flipped.rawlog"), {});
  REQUIRE(run.mounts.size() == 3);
  // Upright, MRPT's first beam looks right (-90 deg); upside down it looks left.
  CHECK(run.mounts[0].theta == Approx(std::numbers::pi / 2).margin(1e-6));
  CHECK(run.mounts[1].theta == Approx(0).margin(1e-6));
  CHECK(run.mounts[2].theta == Approx(-std::numbers::pi / 2).margin(1e-6));
  CHECK(run.mounts[0].x == Approx(0.2));
}

TEST_CASE("read_rawlog refuses a rawlog needing more than [rawlog] max_memory_mib",
          "[localizer][rawlog][bounded]") {
  TempDir dir;
  const auto path = hycar::test::synthetic_path();
  hycar::test::write_actions_rawlog(dir.file("run.rawlog"), hycar::test::synthetic_room_polygons(),
                                    path, false);
  {
    mrpt::io::CFileOutputStream stream(dir.file("run.rawlog").string(), mrpt::io::OpenMode::APPEND);
    mrpt::obs::CObservationComment comment;
    comment.text = "HYCAR-OVERSIZE";
    mrpt::serialization::archiveFrom(stream) << comment;
  }
  // The comment's text now declares 4 GB, in the 32-bit length before it; the file stays small.
  std::string bytes = hycar::test::read_file(dir.file("run.rawlog"));
  const auto at = bytes.rfind("HYCAR-OVERSIZE");
  REQUIRE(at != std::string::npos);
  REQUIRE(bytes.substr(at - 4, 4) == std::string("\x0e\x00\x00\x00", 4));
  bytes.replace(at - 4, 4, "\xf0\xff\xff\xff");
  {
    std::ofstream out(dir.file("huge.rawlog"), std::ios::binary);
    out << bytes;
  }
  CHECK(rawlog_error(dir.file("huge.rawlog")) ==
        dir.file("huge.rawlog").string() +
            ": reading it needs more than the memory cap of 1024 MiB set by [rawlog] "
            "max_memory_mib");
}

TEST_CASE("read_rawlog under the memory cap reads what it reads without", "[localizer][rawlog]") {
  TempDir dir;
  hycar::test::write_actions_rawlog(dir.file("run.rawlog"), hycar::test::synthetic_room_polygons(),
                                    hycar::test::synthetic_path(), true);
  const RecordedRun bounded = read_rawlog(dir.file("run.rawlog"), {});
  const RecordedRun unbounded = hycar::localizer::read_rawlog_unbounded(dir.file("run.rawlog"), {});
  CHECK(bounded.format == unbounded.format);
  CHECK(bounded.entries == unbounded.entries);
  CHECK(bounded.odometry_entries == unbounded.odometry_entries);
  CHECK(bounded.invalid_beams == unbounded.invalid_beams);
  REQUIRE(bounded.sensors.size() == unbounded.sensors.size());
  for (std::size_t i = 0; i < bounded.sensors.size(); ++i) {
    CHECK(bounded.sensors[i].label == unbounded.sensors[i].label);
    CHECK(bounded.sensors[i].kind == unbounded.sensors[i].kind);
    CHECK(bounded.sensors[i].first_mount == unbounded.sensors[i].first_mount);
    CHECK(bounded.sensors[i].mounts == unbounded.sensors[i].mounts);
  }
  REQUIRE(bounded.mounts.size() == unbounded.mounts.size());
  for (std::size_t i = 0; i < bounded.mounts.size(); ++i) {
    const auto &a = bounded.mounts[i], &b = unbounded.mounts[i];
    CHECK((a.id == b.id && a.x == b.x && a.y == b.y && a.theta == b.theta &&
           a.aperture == b.aperture && a.min_range == b.min_range && a.max_range == b.max_range));
  }
  REQUIRE(bounded.steps.size() == unbounded.steps.size());
  for (std::size_t k = 0; k < bounded.steps.size(); ++k) {
    const auto &a = bounded.steps[k], &b = unbounded.steps[k];
    CHECK((a.entry == b.entry && a.time == b.time && a.odometry.dx == b.odometry.dx &&
           a.odometry.dy == b.odometry.dy && a.odometry.dtheta == b.odometry.dtheta));
    REQUIRE(a.readings.size() == b.readings.size());
    for (std::size_t r = 0; r < a.readings.size(); ++r)
      CHECK((a.readings[r].sensor_id == b.readings[r].sensor_id &&
             a.readings[r].range == b.readings[r].range));
  }
}
