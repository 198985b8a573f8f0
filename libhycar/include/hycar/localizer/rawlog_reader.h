#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "hycar/localizer/localizer.h"
#include "hycar/localizer/range_sensor_mount.h"
#include "hycar/localizer/rawlog_options.h"

namespace hycar::localizer {

// One localizer update's input from a rawlog: a sensory frame (actions-sensory frames format) or
// one range observation (observations-only format), with the odometry since the previous step.
struct RawlogStep {
  std::size_t entry = 0;  // index of the frame or observation among the file's objects
  // Seconds since the epoch: the first valid timestamp of the step's observations, range ones
  // first; the previous step's time (0 before the first) when none has one.
  double time = 0;
  Odometry odometry;
  std::vector<RangeReading> readings;
};

// A range sensor of the rawlog and the mounts it became: one per laser beam taken, one per
// sonar. A sensor whose geometry changes mid-log becomes a second sensor with mounts of its own.
struct RawlogSensor {
  std::string label;
  std::string kind;  // laser | sonar
  int first_mount = 0;
  int mounts = 0;
};

// A rawlog, read in full and reduced to what the localizer takes.
struct RecordedRun {
  std::string format;  // actions-sensory-frames | observations | mixed
  std::size_t entries = 0;
  std::size_t odometry_entries = 0;  // movement actions and odometry observations
  std::size_t invalid_beams = 0;     // of the beams taken, those MRPT marked invalid
  std::vector<RawlogSensor> sensors;
  std::vector<RangeSensorMount> mounts;  // mount i has id i
  std::vector<RawlogStep> steps;
};

// Reads an MRPT rawlog (gzip-compressed or not) in either format. Odometry comes from the mean
// of CActionRobotMovement2D actions, or from differences of CObservationOdometry observations;
// readings from CObservation2DRangeScan (options.laser_beams beams spread over the aperture,
// each a mount with aperture 0 at the sensor pose turned by the beam angle, range limits 0 and
// the scan's maxRange) and CObservationRange (a mount per sensor ID with the cone aperture and
// limits; no echo reads as max range). Throws InputError naming the file, and the entry when
// one is at fault: a missing file, one that is not a rawlog, one cut short or corrupt (even
// after good steps: half a log would localize a different run), a sensor with impossible
// limits, a log without odometry or without range observations, and a log whose reading needs
// more than options.max_memory_mib (it is read in a child process under that cap).
RecordedRun read_rawlog(const std::filesystem::path& file, const RawlogOptions& options);

// The same in this process, with no cap on its memory: for callers that bound it themselves
// (a fuzzer's own RSS limit) and for measuring what the cap costs.
RecordedRun read_rawlog_unbounded(const std::filesystem::path& file, const RawlogOptions& options);

}  // namespace hycar::localizer
