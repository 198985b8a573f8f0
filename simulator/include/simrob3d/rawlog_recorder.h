#pragma once

#include <mrpt/core/Clock.h>
#include <mrpt/io/CMemoryStream.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "simrob3d/cycle_observer.h"
#include "simrob3d/range_sensor.h"

namespace simrob3d {

// Simulated time 0 as an MRPT timestamp. MRPT reads the time point 0 as "no timestamp", so the
// simulated clock needs an origin: 2000-01-01T00:00:00Z, plus 1/8 s, because pf-localization
// takes the first column of a ground-truth file for times only when its first two values have
// a fraction (whole numbers there mean rawlog entry indices).
inline constexpr double kRawlogEpoch = 946684800.125;

// The MRPT timestamp of simulated time `t` (s).
mrpt::Clock::time_point rawlog_time(double t);

// Records a run as an MRPT rawlog in the actions / sensory frames format, serialised by MRPT,
// so that MRPT's tools (rawlog-edit, RawLogViewer, pf-localization) and `hycar localize` read
// it. Per cycle, at the time its sensors read:
// - a CActionCollection with one CActionRobotMovement2D: the encoders' increment since the
//   previous frame (zero in the first), with a Gaussian uncertainty of `encoder_noise` of the
//   increment;
// - a CSensoryFrame: one CObservationRange per run of sonars (label SONAR) or infrared rangers
//   (label IR) with the same cone and limits, one measurement per sensor (its pose, ID, reading;
//   max range when nothing answered), and a CObservation2DRangeScan per laser (label LASER,
//   max-range beams marked invalid as a scanner does). Sensors that do not read this cycle are
//   left out.
// Ground truth goes beside it in run_groundtruth.txt, one "time x y phi" line per frame: the
// file pf-localization takes as ground_truth_path_file. Nothing goes into cycles.csv, the
// metrics or the figure.
class RawlogRecorder final : public CycleObserver {
 public:
  RawlogRecorder(const std::vector<RangeSensorSpec>& sensors, double encoder_noise);

  std::string csv_header() const override { return {}; }
  void observe(const CycleRecord& cycle, std::string& cells) override;
  void add_metrics(std::map<std::string, double>&) const override {}
  // run.rawlog (gzip-compressed, as MRPT writes rawlogs) and run_groundtruth.txt.
  void write_files(const std::filesystem::path& dir) const override;
  std::vector<mrpt::math::TPose2D> figure_dots() const override { return {}; }
  std::string figure_label() const override { return {}; }

 private:
  std::vector<RangeSensorSpec> sensors_;
  double encoder_noise_;
  mrpt::io::CMemoryStream rawlog_;  // the serialised objects, in order
  std::string ground_truth_;
};

}  // namespace simrob3d
