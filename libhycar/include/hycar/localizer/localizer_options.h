#pragma once

#include <string>

#include "hycar/config/section_schema.h"

namespace hycar::localizer {

enum class InitMode { Local, Global };
enum class Resampling { Multinomial, Residual, Stratified, Systematic };
enum class Renewal { None, Fixed, Augmented };

// Whether the readings the distance filter left out count against the pose in the match share.
// always: every one does, the quickest to see a kidnap (Table 1's re-localization). when_most:
// only when the filter left out more readings than it kept; otherwise the share is over the
// kept ones, so that a large obstacle the map lacks (a closed doorway filling the front sonars)
// is not taken for a wrong pose, which with `always` restarted global localization in front of
// it and settled on a look-alike dead end 1.5 m away.
enum class FilteredInMatch { Always, WhenMost };
// Where expected-range tables are kept between processes (TableCache).
enum class TableCacheMode { User, Off, Dir };

// [localizer]: Monte Carlo localization on MRPT's particle filter. Distances in m, angles in
// degrees where the key says so.
struct LocalizerOptions {
  bool enabled = false;
  int particles = 1000;
  int global_particles = 0;  // drawn by a global (re)initialisation; 0: from the free area

  // Initialisation.
  InitMode init = InitMode::Local;
  std::string init_pose = "";  // "x y theta_deg", for init = local
  double init_sigma_xy = 0.02;
  double init_sigma_theta_deg = 5.0;

  // Sampled odometry motion model: MRPT's CActionRobotMovement2D Gaussian model, whose standard
  // deviations grow with the distance and the rotation of each increment.
  double motion_xy_per_m = 0.10;
  double motion_xy_per_deg = 0.0001;
  double motion_theta_deg_per_m = 2.0;
  double motion_theta_per_theta = 0.10;
  double motion_min_sigma_xy = 0.002;
  double motion_min_sigma_theta_deg = 0.5;
  // Readings of one scan are not independent; the product of their likelihoods is raised to
  // this power (MRPT's powFactor) so that one update cannot collapse the cloud.
  double likelihood_power = 0.25;

  // MRPT's particle filter.
  Resampling resampling = Resampling::Systematic;
  double resample_ess = 0.5;
  bool kld = false;
  int kld_min_particles = 250;
  int kld_max_particles = 20000;
  double kld_bin_xy = 0.05;
  double kld_bin_theta_deg = 10.0;
  double kld_delta = 0.02;
  double kld_epsilon = 0.05;

  // Samples renewal while not localized.
  Renewal renewal = Renewal::Fixed;
  double renewal_fraction = 0.05;
  double alpha_slow = 0.001;
  double alpha_fast = 0.1;

  // Status and estimate.
  double cluster_radius = 0.10;
  double certainty_radius = 0.05;
  double certainty_heading_deg = 15.0;
  double grouped_radius = 0.05;
  double match_sigmas = 3.0;
  double localized_certainty = 0.5;
  double localized_dispersion = 0.05;
  double localized_match = 0.75;
  double match_smoothing = 0.3;
  int relocalize_after = 10;
  double min_evidence = 0.2;
  bool local_search = true;
  FilteredInMatch filtered_in_match = FilteredInMatch::WhenMost;
  double filtered_match_share = 0.5;  // with when_most
  double probation_m = 2.0;

  // Expected-range tables.
  int table_headings = 72;
  double table_max_memory_mib = 1024;
  TableCacheMode table_cache = TableCacheMode::User;
  std::string table_cache_dir = "";  // with table_cache = dir

  // Scoring against ground truth (only the experiment harness reads these).
  double correct_xy = 0.05;
  double correct_heading_deg = 10.0;
  int found_cycles = 10;

  // Checks across keys, and the per-key ones again for options built in code; InputError naming
  // [localizer] and the key.
  void validate() const;

  struct Pose {
    double x, y, theta;  // m, m, rad
  };
  // init_pose parsed; InputError naming the key when it is not three numbers.
  Pose initial_pose() const;

  static constexpr int kMaxParticles = 1000000;
  static const config::SectionSchema<LocalizerOptions>& schema();
};

}  // namespace hycar::localizer
