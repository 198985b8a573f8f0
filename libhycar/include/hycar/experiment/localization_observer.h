#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hycar/experiment/localization_score.h"
#include "hycar/localizer/localizer.h"
#include "simrob3d/cycle_observer.h"
#include "simrob3d/range_sensor.h"

namespace hycar::maps {
class GridMap;
}

namespace hycar::experiment {

struct ExperimentScenario;

// The localizer riding along a run: it reads the frames the controller reads and the map, never
// the world, and is scored against ground truth (Table 1). The simulator runs it without knowing
// what it is; the HyCAR controller will carry the localizer itself.
class LocalizationObserver final : public simrob3d::CycleObserver {
 public:
  // InputError naming the scenario file for options that only the map can refute (an initial
  // pose in a wall).
  LocalizationObserver(const ExperimentScenario& scenario, const hycar::maps::GridMap& grid,
                       const std::vector<simrob3d::RangeSensorSpec>& sensors, std::uint64_t seed);
  ~LocalizationObserver() override;

  std::string csv_header() const override;
  void observe(const simrob3d::CycleRecord& cycle, std::string& cells) override;
  void add_metrics(std::map<std::string, double>& metrics) const override;
  void write_files(const std::filesystem::path& dir) const override;
  std::vector<mrpt::math::TPose2D> figure_dots() const override { return estimates_; }
  std::string figure_label() const override { return "estimate (magenta)"; }
  // The video frame's: a subsample of the particles, the estimate and the readings the distance
  // filter left out.
  void draw_frame(simrob3d::FrameDrawing& frame) const override;

 private:
  // One localizer mount per sonar, infrared sensor and laser beam, in frame order.
  std::vector<hycar::localizer::RangeSensorMount> mounts_;
  std::map<std::pair<int, int>, int> mount_of_;  // (sensor id, beam) -> mount id
  std::vector<std::pair<int, int>> reading_of_;  // mount id -> (sensor id, beam)
  std::unique_ptr<hycar::localizer::Localizer> localizer_;
  std::unique_ptr<hycar::experiment::LocalizationScore> score_;
  std::vector<mrpt::math::TPose2D> estimates_;
  std::string tum_;
};

}  // namespace hycar::experiment
