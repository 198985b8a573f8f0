#include "hycar/experiment/localization_observer.h"

#include <cmath>
#include <cstdio>

#include "hycar/abi/abi_frame.h"
#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"
#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/particle_layer.h"
#include "hycar/localizer/particle_subsample.h"
#include "simrob3d/tum_line.h"

namespace hycar::experiment {

using simrob3d::CycleRecord;
using simrob3d::RangeSensorSpec;

LocalizationObserver::LocalizationObserver(const ExperimentScenario& sc,
                                           const hycar::maps::GridMap& grid,
                                           const std::vector<RangeSensorSpec>& sensors,
                                           std::uint64_t seed) {
  std::vector<SR3_SensorInfo> infos;
  for (const auto& s : sensors)
    infos.push_back(s.info());
  RobotModel robot;
  robot.mounts = abi::mounts_from_abi(infos.data(), static_cast<int>(infos.size()));
  mounts_ = hycar::localizer::mounts_of(robot);
  for (std::size_t i = 0; i < robot.mounts.size(); ++i) {
    mount_of_[{robot.mounts[i].sensor, robot.mounts[i].beam}] = static_cast<int>(i);
    reading_of_.emplace_back(robot.mounts[i].sensor, robot.mounts[i].beam);
  }
  try {
    localizer_ = std::make_unique<hycar::localizer::Localizer>(sc.localizer, sc.sonar_model, grid,
                                                               mounts_, seed);
  } catch (const hycar::InputError& e) {
    // Checks against the map (an initial pose in a wall) can only run now; they still name the
    // scenario file.
    throw e.in_file(sc.sim.file);
  }
  score_ = std::make_unique<hycar::experiment::LocalizationScore>(sc.scoring());
}

LocalizationObserver::~LocalizationObserver() = default;

std::string LocalizationObserver::csv_header() const {
  return ",est_x,est_y,est_theta,err_xy,err_theta,certainty,dispersion_xy,dispersion_theta,"
         "grouped,match,localized,particles,filtered,renewed,relocalizing";
}

void LocalizationObserver::observe(const CycleRecord& c, std::string& cells) {
  const SensorFrame frame = abi::frame_from_abi(*c.frame);
  std::vector<hycar::localizer::RangeReading> readings;
  readings.reserve(frame.readings.size());
  for (const RangeReading& r : frame.readings)
    readings.push_back({mount_of_.at({r.sensor, r.beam}), r.range});
  const auto& est = localizer_->update(frame.odometry, readings);
  score_->add(c.cycle, est, c.truth);
  estimates_.push_back(est.estimate.pose);
  const auto& e = est.estimate;
  char buf[256];
  std::snprintf(
      buf, sizeof buf, ",%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.6f,%.6f,%.4f,%.4f,%d,%d,%zu,%d,%d",
      e.pose.x, e.pose.y, e.pose.phi, score_->last_error_xy(), score_->last_error_theta(),
      e.certainty, e.dispersion_xy, e.dispersion_theta, e.grouped, est.match, est.localized ? 1 : 0,
      est.particles, est.filtered.size(), est.renewed, est.relocalizing ? 1 : 0);
  cells += buf;
  tum_ += simrob3d::tum_line(frame.time, e.pose);
}

void LocalizationObserver::draw_frame(simrob3d::FrameDrawing& frame) const {
  simrob3d::FigureLayer estimate;
  const auto& state = localizer_->state();
  const auto& e = state.estimate.pose;
  estimate.markers.push_back({e.x, e.y});
  estimate.lines.push_back(
      {{e.x, e.y}, {e.x + 0.1 * std::cos(e.phi), e.y + 0.1 * std::sin(e.phi)}});
  estimate.bgr[0] = estimate.bgr[2] = 180;
  frame.layers.push_back(particle_layer(hycar::localizer::particle_subsample(
      localizer_->particles(), hycar::localizer::kDrawnParticles)));
  frame.layers.push_back(std::move(estimate));
  for (const auto& f : state.filtered)
    frame.left_out.push_back(reading_of_.at(static_cast<std::size_t>(f.sensor_id)));
  char line[160];
  std::snprintf(line, sizeof line,
                "localizer: %d particles, error %.3f m, certainty %.2f, %zu readings left out, %s",
                state.particles, score_->last_error_xy(), state.estimate.certainty,
                state.filtered.size(), state.localized ? "localized" : "not localized");
  frame.captions.push_back(line);
}

void LocalizationObserver::add_metrics(std::map<std::string, double>& metrics) const {
  for (const auto& [key, value] : score_->metrics())
    metrics[key] = value;
}

void LocalizationObserver::write_files(const std::filesystem::path& dir) const {
  hycar::write_atomically(dir / "trajectory_est.tum", [&](std::ostream& o) { o << tum_; });
}

}  // namespace hycar::experiment
