#include "simrob3d/rawlog_recorder.h"

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hycar/core/atomic_file.h"

namespace simrob3d {
namespace {

using mrpt::obs::CObservation2DRangeScan;
using mrpt::obs::CObservationRange;

// Sonars and infrared rangers with the same cone and limits share one CObservationRange, whose
// aperture and limits hold for all its measurements.
bool same_ranger(const RangeSensorSpec& a, const RangeSensorSpec& b) {
  const SR3_SensorInfo x = a.info(), y = b.info();
  return x.kind == y.kind && x.aperture == y.aperture && x.min_range == y.min_range &&
         x.max_range == y.max_range;
}

CObservationRange::Ptr ranger_observation(const RangeSensorSpec& s, mrpt::Clock::time_point t) {
  auto o = CObservationRange::Create();
  const SR3_SensorInfo info = s.info();
  o->sensorLabel = s.kind == SR3_SONAR ? "SONAR" : "IR";
  o->timestamp = t;
  o->minSensorDistance = static_cast<float>(info.min_range);
  o->maxSensorDistance = static_cast<float>(info.max_range);
  o->sensorConeApperture = static_cast<float>(info.aperture);
  return o;
}

CObservation2DRangeScan::Ptr laser_observation(const RangeSensorSpec& s, const SR3_Reading* beams,
                                               mrpt::Clock::time_point t) {
  auto scan = CObservation2DRangeScan::Create();
  scan->sensorLabel = "LASER";
  scan->timestamp = t;
  // Beams spread evenly from -aperture/2 to +aperture/2, counterclockwise, as MRPT's
  // rightToLeft scans; a one-beam laser looks straight along its axis.
  scan->aperture = s.beams > 1 ? static_cast<float>(s.aperture) : 0.0f;
  scan->rightToLeft = true;
  scan->maxRange = static_cast<float>(s.max_range);
  // The noise is a fraction of the range: this is its sigma at max range, the largest.
  scan->stdError = static_cast<float>(s.noise * s.max_range);
  scan->sensorPose = mrpt::poses::CPose3D(s.x, s.y, 0, s.theta, 0, 0);
  scan->resizeScan(static_cast<std::size_t>(s.beams));
  for (int b = 0; b < s.beams; ++b) {
    const auto i = static_cast<std::size_t>(b);
    scan->setScanRange(i, static_cast<float>(beams[b].range));
    // A scanner marks a beam without an echo invalid; the simulator reports max range there.
    scan->setScanRangeValidity(i, beams[b].range < s.max_range);
  }
  return scan;
}

// The encoders' increment with MRPT's Gaussian odometry model: sigma grows by `encoder_noise`
// of the distance (position) and of the turn (heading), as the simulator's encoder error does.
mrpt::obs::CActionCollection odometry_action(const SR3_SensorFrame& frame, double encoder_noise,
                                             mrpt::Clock::time_point t) {
  mrpt::obs::CActionRobotMovement2D::TMotionModelOptions model;
  model.modelSelection = mrpt::obs::CActionRobotMovement2D::mmGaussian;
  // The floors (1 mm, 0.1 deg) keep a standing robot's covariance invertible: MRPT draws
  // samples from it through its Cholesky factor.
  model.gaussianModel = {encoder_noise, 0, 0, encoder_noise, 0.001, 0.1 * M_PI / 180};
  mrpt::obs::CActionRobotMovement2D move;
  move.computeFromOdometry(mrpt::poses::CPose2D(frame.odom_dx, frame.odom_dy, frame.odom_dtheta),
                           model);
  move.timestamp = t;
  mrpt::obs::CActionCollection actions;
  actions.insert(move);
  return actions;
}

}  // namespace

mrpt::Clock::time_point rawlog_time(double t) {
  return mrpt::Clock::fromDouble(kRawlogEpoch + t);
}

RawlogRecorder::RawlogRecorder(const std::vector<RangeSensorSpec>& sensors, double encoder_noise)
    : sensors_(sensors),
      encoder_noise_(encoder_noise),
      ground_truth_(
          "% time x y phi: the true pose when each sensory frame of run.rawlog was "
          "taken (MRPT timestamps, s; m; rad)\n") {}

void RawlogRecorder::observe(const CycleRecord& c, std::string&) {
  const SR3_SensorFrame& frame = *c.frame;
  const mrpt::Clock::time_point t = rawlog_time(frame.time);
  mrpt::obs::CSensoryFrame observations;
  CObservationRange::Ptr ranger;
  const RangeSensorSpec* ranger_spec = nullptr;
  std::size_t next = 0;
  const auto count = static_cast<std::size_t>(frame.reading_count);
  for (const RangeSensorSpec& s : sensors_) {
    // Readings come in sensor order, for the sensors that read this cycle only.
    if (next >= count || frame.readings[next].sensor_id != s.id)
      continue;
    if (s.kind == SR3_LASER) {
      observations.insert(laser_observation(s, frame.readings + next, t));
      next += static_cast<std::size_t>(s.beams);
      continue;
    }
    if (!ranger || !same_ranger(*ranger_spec, s)) {
      ranger = ranger_observation(s, t);
      ranger_spec = &s;
      observations.insert(ranger);
    }
    CObservationRange::TMeasurement m;
    m.sensorID = s.id;
    m.sensorPose = mrpt::math::TPose3D(s.x, s.y, 0, s.theta, 0, 0);
    m.sensedDistance = static_cast<float>(frame.readings[next++].range);
    ranger->sensedData.push_back(m);
  }
  auto archive = mrpt::serialization::archiveFrom(rawlog_);
  archive << odometry_action(frame, encoder_noise_, t) << observations;

  char line[160];
  std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f\n", kRawlogEpoch + frame.time, c.truth.x,
                c.truth.y, c.truth.phi);
  ground_truth_ += line;
}

void RawlogRecorder::write_files(const std::filesystem::path& dir) const {
  hycar::write_atomically_via_path(dir / "run.rawlog", [this](const std::filesystem::path& tmp) {
    mrpt::io::CFileGZOutputStream out;
    if (!out.open(tmp.string()))
      throw std::runtime_error("cannot open " + tmp.string() + " for writing");
    const auto size = static_cast<std::size_t>(rawlog_.getTotalBytesCount());
    if (out.Write(rawlog_.getRawBufferData(), size) != size)
      throw std::runtime_error("cannot write " + tmp.string());
    out.close();
  });
  hycar::write_atomically(dir / "run_groundtruth.txt",
                          [this](std::ostream& o) { o << ground_truth_; });
}

}  // namespace simrob3d
