#pragma once

#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/random/RandomGenerators.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "hycar/core/sensor_frame.h"
#include "hycar/localizer/localizer_options.h"
#include "hycar/localizer/observation_model.h"
#include "hycar/localizer/pose_estimate.h"
#include "hycar/localizer/sonar_mcl.h"
#include "hycar/localizer/sonar_model_options.h"

namespace hycar::maps {
class GridMap;
}

namespace hycar::localizer {

// Encoder odometry since the previous update, in the previous robot frame.
using Odometry = hycar::Odometry;

// A reading the distance filter left out, for the functional layer's map updater: where it hit
// under the current estimate.
struct FilteredReading {
  int sensor_id = 0;
  double range = 0;
  double p_short = 0;
  double hit_x = 0, hit_y = 0;
};

// The localizer's output after one update (the blackboard slot's content).
struct LocalizerState {
  std::uint64_t update = 0;
  PoseEstimate estimate;
  double match = 0;           // share of this update's readings the map explains at the estimate
  double match_smoothed = 0;  // its exponential average, which the status uses
  bool localized = false;
  int particles = 0;
  int renewed = 0;            // particles redrawn uniformly in this update
  bool relocalizing = false;  // this update restarted global localization
  bool blocked = false;       // the odometry's motion would have put the cloud off the map
  bool on_probation = false;  // LocalizerOptions::probation_m
  double evidence = 0;        // share of this update's readings that see something
  bool held = false;          // too little evidence: the pose followed the odometry
  bool searching = false;     // this update restarted localization around the last good pose
  int relocalizations = 0;    // so far
  std::vector<FilteredReading> filtered;  // this update's
};

// Monte Carlo localization from odometry and range readings in a known grid map: MRPT's
// particle filter (SonarMcl), samples renewal, the estimate of the dominant cluster, the
// localized status and re-localization.
class Localizer {
 public:
  // Builds one expected-range table per kind of sensor from the grid (within the options'
  // memory cap) and initialises the particles as the options say. InputError for bad options
  // ([localizer], [sonar_model]) and for an initial pose outside the map's free space.
  Localizer(const LocalizerOptions& options, const SonarModelOptions& model_options,
            const maps::GridMap& grid, std::vector<RangeSensorMount> sensors, std::uint64_t seed);
  // The same with expected ranges from the given factory (e.g. ray casting for long-range
  // lasers).
  Localizer(const LocalizerOptions& options, const SonarModelOptions& model_options,
            const maps::GridMap& grid, std::vector<RangeSensorMount> sensors, std::uint64_t seed,
            const ObservationModel::OracleFactory& oracles);
  ~Localizer();
  Localizer(const Localizer&) = delete;
  Localizer& operator=(const Localizer&) = delete;

  const LocalizerState& update(const Odometry& odometry, const std::vector<RangeReading>& readings);
  const LocalizerState& state() const { return state_; }

  void initialize_global();
  void initialize_local(const LocalizerOptions::Pose& pose);

  const SonarMcl& particles() const { return *pdf_; }
  const ObservationModel& observation_model() const { return *model_; }
  const LocalizerOptions& options() const { return options_; }

 private:
  // These draw from the thread's MRPT generator: call them with this localizer's swapped in.
  mrpt::math::TPose2D uniform_free_pose();
  void draw_global();
  void draw_local(const LocalizerOptions::Pose& pose);
  // Around the last good pose, spread by what the odometry may have erred since.
  void draw_search();
  void renew(int count);
  void refresh_state(bool scored);
  // One particle-filter update: the motion, the readings' weights, the resampling.
  void filter_step(const Odometry& odometry, const std::vector<RangeReading>& readings);
  bool motion_blocked() const;

  LocalizerOptions options_;
  SonarModelOptions model_options_;
  const maps::GridMap& grid_;
  std::unique_ptr<ObservationModel> model_;
  std::unique_ptr<SonarMcl> pdf_;
  mrpt::bayes::CParticleFilter filter_;
  mrpt::random::CRandomGenerator rng_;
  std::vector<std::uint32_t> free_cells_;  // where global samples are drawn
  int global_draw_ = 0;                    // particles a global draw makes
  LocalizerState state_;
  bool trusted_ = false;  // localized once since the last (re)initialisation, or told the pose
  int bad_streak_ = 0;
  bool match_fresh_ = true;    // no reading scored since the last (re)initialisation
  double probation_left_ = 0;  // m still to travel localized after a global draw
  double w_slow_ = 0, w_fast_ = 0;
  SonarMcl::Cloud previous_;                      // the cloud before this update's motion
  std::optional<mrpt::math::TPose2D> last_good_;  // the estimate when last localized on evidence
  double travelled_since_good_ = 0;               // m of odometry since
  bool searched_ = false;  // the search around last_good_ was made, and failed so far
};

}  // namespace hycar::localizer
