#include "hycar/localizer/rawlog_reader.h"

#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/serialization/CArchive.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <sstream>

#include "hycar/core/bounded_read.h"
#include "hycar/core/input_error.h"

namespace hycar {
// How a RecordedRun crosses from the bounded child that read it (read_within_memory_cap): as
// CBOR, which keeps every double bit for bit.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Odometry, dx, dy, dtheta)
namespace localizer {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RangeReading, sensor_id, range)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RangeSensorMount, id, x, y, theta, aperture, min_range,
                                   max_range)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RawlogStep, entry, time, odometry, readings)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RawlogSensor, label, kind, first_mount, mounts)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RecordedRun, format, entries, odometry_entries, invalid_beams,
                                   sensors, mounts, steps)
}  // namespace localizer
}  // namespace hycar

namespace hycar::localizer {
namespace {

namespace fs = std::filesystem;
using mrpt::obs::CObservation;
using mrpt::obs::CObservation2DRangeScan;
using mrpt::obs::CObservationRange;

// MRPT reads a bool as the file's byte, whatever it is (fuzz_rawlog found a scan whose
// rightToLeft holds 9), and loading a bool that is neither 0 nor 1 is undefined: its byte is read
// instead, any byte but 0 being true as MRPT's writer meant it.
bool stored_bool(const bool& b) {
  unsigned char byte = 0;
  std::memcpy(&byte, &b, 1);
  return byte != 0;
}

// MRPT's exception text is a multi-line report with a backtrace per nesting level; its innermost
// "Message:" line is the one that says what went wrong.
std::string mrpt_reason(const std::exception& e) {
  std::istringstream in(e.what());
  std::string line, reason;
  while (std::getline(in, line)) {
    const auto at = line.find("Message:");
    if (at != std::string::npos)
      reason = line.substr(at + 8);
  }
  if (reason.empty()) {
    std::istringstream first(e.what());
    std::getline(first, reason);
  }
  const auto begin = reason.find_first_not_of(" \t");
  return begin == std::string::npos ? std::string("unknown error") : reason.substr(begin);
}

std::string entry_name(std::size_t entry) {
  return "entry " + std::to_string(entry);
}

std::optional<double> seconds(mrpt::Clock::time_point t) {
  if (t == mrpt::Clock::time_point())
    return std::nullopt;
  return mrpt::Clock::toDouble(t);
}

std::string degrees(double rad) {
  std::ostringstream s;
  s << rad * 180 / std::numbers::pi << " deg";
  return s.str();
}

// A laser as its scans describe it; scans that differ in any of these need mounts of their own.
struct LaserGeometry {
  std::string label;
  std::size_t size = 0;
  float aperture = 0;
  bool right_to_left = true;
  float max_range = 0;
  double x = 0, y = 0, yaw = 0, pitch = 0, roll = 0;
  bool operator==(const LaserGeometry&) const = default;
};

struct LaserMounts {
  LaserGeometry geometry;
  std::vector<std::size_t> beams;  // scan indices taken
  int first_mount = 0;
};

struct SonarGeometry {
  std::string label;
  int sensor_id = 0;
  double x = 0, y = 0, yaw = 0;
  float aperture = 0, min_range = 0, max_range = 0;
  bool operator==(const SonarGeometry&) const = default;
};

// Indices of `count` beams spread evenly over a scan of `size`, both ends included.
std::vector<std::size_t> spread(std::size_t size, int count) {
  std::vector<std::size_t> beams;
  const auto n = static_cast<std::size_t>(count);
  if (n >= size) {
    for (std::size_t i = 0; i < size; ++i)
      beams.push_back(i);
  } else if (n == 1) {
    beams.push_back(size / 2);
  } else {
    for (std::size_t k = 0; k < n; ++k)
      beams.push_back(static_cast<std::size_t>(std::lround(
          static_cast<double>(k) * static_cast<double>(size - 1) / static_cast<double>(n - 1))));
  }
  return beams;
}

class RunBuilder {
 public:
  RunBuilder(const fs::path& file, const RawlogOptions& options)
      : file_(file.string()), options_(options) {}

  void add(const mrpt::serialization::CSerializable::Ptr& object, std::size_t entry) {
    using namespace mrpt::obs;
    if (auto rawlog = std::dynamic_pointer_cast<CRawlog>(object)) {
      // A whole CRawlog serialised as one object: its items are the entries.
      for (std::size_t i = 0; i < rawlog->size(); ++i)
        add(rawlog->getAsGeneric(i), i);
      return;
    }
    ++run_.entries;
    if (auto actions = std::dynamic_pointer_cast<CActionCollection>(object)) {
      frames_ = true;
      if (auto motion = actions->getBestMovementEstimation()) {
        pending_ = pending_ + motion->poseChange->getMeanVal();
        ++run_.odometry_entries;
      }
    } else if (auto frame = std::dynamic_pointer_cast<CSensoryFrame>(object)) {
      frames_ = true;
      add_frame(*frame, entry);
    } else if (auto odometry = std::dynamic_pointer_cast<CObservationOdometry>(object)) {
      observations_ = true;
      add_odometry(odometry->odometry);
    } else if (auto observation = std::dynamic_pointer_cast<CObservation>(object)) {
      std::vector<RangeReading> readings;
      if (take_readings(*observation, entry, readings)) {
        observations_ = true;
        emit(entry, std::move(readings), seconds(observation->timestamp), std::nullopt);
      }
    }
  }

  const RecordedRun& run() const { return run_; }

  RecordedRun finish() {
    if (run_.entries == 0)
      throw InputError({.file = file_}, "the rawlog is empty");
    if (run_.mounts.empty())
      throw InputError({.file = file_},
                       "no range observation (CObservation2DRangeScan or CObservationRange) in " +
                           std::to_string(run_.entries) + " entries: nothing to localize with");
    if (run_.odometry_entries == 0)
      throw InputError({.file = file_},
                       "no odometry (CActionRobotMovement2D actions or CObservationOdometry "
                       "observations) in " +
                           std::to_string(run_.entries) + " entries");
    run_.format = frames_ && observations_ ? "mixed"
                  : frames_                ? "actions-sensory-frames"
                                           : "observations";
    return std::move(run_);
  }

 private:
  void add_odometry(const mrpt::poses::CPose2D& odometry) {
    // Before the first reading there is no earlier pose to take a difference from.
    if (last_odometry_)
      pending_ = pending_ + (odometry - *last_odometry_);
    last_odometry_ = odometry;
    ++run_.odometry_entries;
  }

  void add_frame(const mrpt::obs::CSensoryFrame& frame, std::size_t entry) {
    std::vector<RangeReading> readings;
    std::optional<double> range_time, other_time;
    for (std::size_t i = 0; i < frame.size(); ++i) {
      const auto observation = frame.getObservationByIndex(i);
      const auto t = seconds(observation->timestamp);
      if (take_readings(*observation, entry, readings)) {
        if (!range_time)
          range_time = t;
      } else if (!other_time) {
        other_time = t;
      }
    }
    // Every frame is a step, as in pf-localization, so that steps number alike in both.
    emit(entry, std::move(readings), range_time, other_time);
  }

  void emit(std::size_t entry, std::vector<RangeReading> readings, std::optional<double> time,
            std::optional<double> fallback) {
    RawlogStep step;
    step.entry = entry;
    if (time)
      last_time_ = *time;
    else if (fallback)
      last_time_ = *fallback;
    step.time = last_time_;
    step.odometry = {pending_.x(), pending_.y(), pending_.phi()};
    step.readings = std::move(readings);
    run_.steps.push_back(std::move(step));
    pending_ = mrpt::poses::CPose2D();
  }

  // Appends the observation's readings; false when it is not a range observation.
  bool take_readings(const CObservation& observation, std::size_t entry,
                     std::vector<RangeReading>& readings) {
    if (const auto* scan = dynamic_cast<const CObservation2DRangeScan*>(&observation)) {
      take_scan(*scan, entry, readings);
      return true;
    }
    if (const auto* sonar = dynamic_cast<const CObservationRange*>(&observation)) {
      take_sonar(*sonar, entry, readings);
      return true;
    }
    return false;
  }

  void take_scan(const CObservation2DRangeScan& scan, std::size_t entry,
                 std::vector<RangeReading>& readings) {
    if (scan.getScanSize() == 0)
      return;
    const LaserMounts& laser = laser_of(scan, entry);
    for (std::size_t k = 0; k < laser.beams.size(); ++k) {
      const std::size_t i = laser.beams[k];
      const double r = scan.getScanRange(i);
      const int id = laser.first_mount + static_cast<int>(k);
      if (scan.getScanRangeValidity(i) && std::isfinite(r) && r > 0) {
        readings.push_back({id, r});
        continue;
      }
      ++run_.invalid_beams;
      if (options_.invalid_beams == InvalidBeams::Max)
        readings.push_back({id, static_cast<double>(scan.maxRange)});
    }
  }

  const LaserMounts& laser_of(const CObservation2DRangeScan& scan, std::size_t entry) {
    const LaserGeometry g{.label = scan.sensorLabel,
                          .size = scan.getScanSize(),
                          .aperture = scan.aperture,
                          .right_to_left = stored_bool(scan.rightToLeft),
                          .max_range = scan.maxRange,
                          .x = scan.sensorPose.x(),
                          .y = scan.sensorPose.y(),
                          .yaw = scan.sensorPose.yaw(),
                          .pitch = scan.sensorPose.pitch(),
                          .roll = scan.sensorPose.roll()};
    for (const LaserMounts& l : lasers_) {
      if (l.geometry == g)
        return l;
    }
    const std::string name = "laser '" + g.label + "'";
    if (!(g.max_range > 0) || !std::isfinite(g.max_range))
      throw InputError({.file = file_, .entity = entry_name(entry)},
                       name + " has maxRange " + std::to_string(g.max_range) +
                           "; it must be a finite number > 0");
    if (!(g.aperture >= 0) || !std::isfinite(g.aperture))
      throw InputError({.file = file_, .entity = entry_name(entry)},
                       name + " has aperture " + std::to_string(g.aperture) +
                           "; it must be a finite number >= 0");
    LaserMounts& l = lasers_.emplace_back();
    l.geometry = g;
    l.beams = spread(g.size, options_.laser_beams);
    l.first_mount = static_cast<int>(run_.mounts.size());
    for (const std::size_t i : l.beams) {
      // The beam's heading on the floor plane: a scanner mounted upside down (roll pi) sweeps
      // the other way.
      const double a = scan.getScanAngle(i);
      const auto d = scan.sensorPose.rotateVector({std::cos(a), std::sin(a), 0});
      run_.mounts.push_back({.id = static_cast<int>(run_.mounts.size()),
                             .x = g.x,
                             .y = g.y,
                             .theta = std::atan2(d.y, d.x),
                             .aperture = 0,
                             .min_range = 0,
                             .max_range = g.max_range});
    }
    count_sensor(g.label, "laser", static_cast<int>(l.beams.size()));
    return l;
  }

  void take_sonar(const CObservationRange& sonar, std::size_t entry,
                  std::vector<RangeReading>& readings) {
    for (const auto& m : sonar.sensedData) {
      const int id = sonar_mount(sonar, m, entry);
      const double r = m.sensedDistance;
      // MRPT stores 0 when no echo came back.
      readings.push_back({id, std::isfinite(r) && r > 0 ? r : run_.mounts[id].max_range});
    }
  }

  int sonar_mount(const CObservationRange& sonar, const CObservationRange::TMeasurement& m,
                  std::size_t entry) {
    const SonarGeometry g{.label = sonar.sensorLabel,
                          .sensor_id = m.sensorID,
                          .x = m.sensorPose.x,
                          .y = m.sensorPose.y,
                          .yaw = m.sensorPose.yaw,
                          .aperture = sonar.sensorConeApperture,
                          .min_range = sonar.minSensorDistance,
                          .max_range = sonar.maxSensorDistance};
    for (std::size_t i = 0; i < sonars_.size(); ++i) {
      if (sonars_[i].first == g)
        return sonars_[i].second;
    }
    const std::string name = "sonar '" + g.label + "' sensor " + std::to_string(g.sensor_id);
    const InputLocation where{.file = file_, .entity = entry_name(entry)};
    if (!(g.aperture >= 0 && g.aperture < std::numbers::pi))
      throw InputError(where, name + " has a cone of " + degrees(g.aperture) +
                                  "; the localizer takes cones from 0 to below 180 deg");
    if (!(g.min_range >= 0) || !(g.max_range > g.min_range) || !std::isfinite(g.max_range))
      throw InputError(where, name + " has range limits " + std::to_string(g.min_range) + ".." +
                                  std::to_string(g.max_range) +
                                  " m; they must be finite with 0 <= min < max");
    const int id = static_cast<int>(run_.mounts.size());
    run_.mounts.push_back({.id = id,
                           .x = g.x,
                           .y = g.y,
                           .theta = g.yaw,
                           .aperture = g.aperture,
                           .min_range = g.min_range,
                           .max_range = g.max_range});
    sonars_.emplace_back(g, id);
    count_sensor(g.label, "sonar", 1);
    return id;
  }

  void count_sensor(const std::string& label, const std::string& kind, int mounts) {
    for (RawlogSensor& s : run_.sensors) {
      if (s.label == label && s.kind == kind) {
        s.mounts += mounts;
        return;
      }
    }
    run_.sensors.push_back({.label = label, .kind = kind, .mounts = mounts});
  }

  std::string file_;
  const RawlogOptions& options_;
  RecordedRun run_;
  std::vector<LaserMounts> lasers_;
  std::vector<std::pair<SonarGeometry, int>> sonars_;
  mrpt::poses::CPose2D pending_;
  std::optional<mrpt::poses::CPose2D> last_odometry_;
  double last_time_ = 0;
  bool frames_ = false, observations_ = false;
};

}  // namespace

RecordedRun read_rawlog(const fs::path& file, const RawlogOptions& options) {
  const std::string cbor = read_within_memory_cap(
      file, {.mib = options.max_memory_mib, .setting = "[rawlog] max_memory_mib"}, [&] {
        const auto bytes = nlohmann::json::to_cbor(read_rawlog_unbounded(file, options));
        return std::string(bytes.begin(), bytes.end());
      });
  return nlohmann::json::from_cbor(cbor).get<RecordedRun>();
}

RecordedRun read_rawlog_unbounded(const fs::path& file, const RawlogOptions& options) {
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw InputError({.file = file.string()}, "no such file");
  if (!fs::is_regular_file(file, ec))
    throw InputError({.file = file.string()}, "not a regular file");
  mrpt::io::CFileGZInputStream stream;
  if (!stream.open(file.string()))
    throw InputError({.file = file.string()}, "cannot be opened for reading");
  auto archive = mrpt::serialization::archiveFrom(stream);

  RunBuilder builder(file, options);
  for (std::size_t entry = 0;; ++entry) {
    mrpt::serialization::CSerializable::Ptr object;
    try {
      archive >> object;
    } catch (const mrpt::serialization::CExceptionEOF&) {
      break;
    } catch (const std::exception& e) {
      const InputLocation where{.file = file.string(), .entity = entry_name(entry)};
      if (entry == 0)
        throw InputError(where, "not an MRPT rawlog, or corrupt (MRPT: " + mrpt_reason(e) + ")");
      throw InputError(where, "the rawlog is cut short or corrupt here, after " +
                                  std::to_string(builder.run().steps.size()) +
                                  " complete steps (MRPT: " + mrpt_reason(e) +
                                  "); nothing was localized");
    }
    builder.add(object, entry);
  }
  return builder.finish();
}

}  // namespace hycar::localizer
