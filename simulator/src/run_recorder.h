#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "simrob3d/cycle_observer.h"
#include "simrob3d/kinematics.h"
#include "simrob3d/range_sensor.h"

namespace hycar::maps {
struct Environment;
}

namespace simrob3d {

class FrameSink;
class World;
struct Scenario;

// The record of one run: cycles.csv (the host's columns, the controller's, each observer's, then
// every reading), the controller's trace,
// the true and odometry trajectories, the figure, metrics.json and timing.json, and the video
// when there is one, written together into the run directory or not at all.
class RunRecorder {
 public:
  // `telemetry_header`: the controller's own columns (comma-separated, empty for none), which
  // follow the host's in cycles.csv.
  RunRecorder(const std::vector<RangeSensorSpec>& sensors,
              const std::vector<CycleObserver*>& observers, const World& world,
              std::size_t obstacles, const std::string& telemetry_header);

  // One cycle, once the world has stepped: `observer_cells` are what the observers appended for
  // it, `odom` what the encoders measured over it, `trace` the controller's trace lines.
  void record(const CycleRecord& cycle, const std::string& observer_cells,
              const std::vector<SR3_Reading>& readings, const Motion& odom, const World& world,
              const std::string& trace);

  double distance() const { return distance_; }
  const mrpt::math::TPose2D& odometry_end() const { return odom_path_.back(); }

  void write(const std::filesystem::path& run_dir, const Scenario& scenario, std::uint64_t seed,
             const std::string& controller, const std::map<std::string, double>& metrics,
             double wall_s, const hycar::maps::Environment& env, const World& world,
             const std::string& config, const std::vector<FrameSink*>& sinks) const;

 private:
  const std::vector<RangeSensorSpec>& sensors_;
  std::vector<CycleObserver*> observers_;
  std::string csv_;
  bool telemetry_ = false;
  std::string trace_;  // controller_trace.txt
  std::string tum_true_, tum_odom_;
  std::vector<mrpt::math::TPose2D> truth_, odom_path_;
  std::vector<std::vector<mrpt::math::TPoint2D>> obstacle_paths_;
  double distance_ = 0;
};

}  // namespace simrob3d
