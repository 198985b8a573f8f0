#include "hycar/localizer/localizer_options.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "hycar/core/input_error.h"

namespace hycar::localizer {
namespace {

constexpr const char* kSection = "localizer";

[[noreturn]] void reject(const std::string& key, const std::string& problem) {
  throw InputError({.section = kSection, .key = key}, problem);
}

}  // namespace

LocalizerOptions::Pose LocalizerOptions::initial_pose() const {
  std::istringstream in(init_pose);
  double x = 0, y = 0, theta_deg = 0;
  std::string rest;
  if (!(in >> x >> y >> theta_deg) || (in >> rest) || !std::isfinite(x) || !std::isfinite(y) ||
      !std::isfinite(theta_deg))
    reject("init_pose", "expected 'x y theta_deg' (three numbers), got '" + init_pose + "'");
  return {x, y, theta_deg * std::numbers::pi / 180};
}

void LocalizerOptions::validate() const {
  if (table_cache == TableCacheMode::Dir && table_cache_dir.empty())
    reject("table_cache_dir", "table_cache = dir needs the directory");
  if (particles < 1 || particles > kMaxParticles)
    reject("particles", "must be in [1, " + std::to_string(kMaxParticles) + "], got " +
                            std::to_string(particles));
  if (global_particles < 0 || global_particles > kMaxParticles)
    reject("global_particles", "must be in [0, " + std::to_string(kMaxParticles) + "]");
  if (init == InitMode::Local) {
    if (init_pose.empty())
      reject("init_pose", "init = local needs the initial pose 'x y theta_deg'");
    initial_pose();
  }
  const std::pair<const char*, double> positive[] = {
      {"init_sigma_xy", init_sigma_xy},
      {"init_sigma_theta_deg", init_sigma_theta_deg},
      {"cluster_radius", cluster_radius},
      {"certainty_radius", certainty_radius},
      {"certainty_heading_deg", certainty_heading_deg},
      {"grouped_radius", grouped_radius},
      {"match_sigmas", match_sigmas},
      {"kld_bin_xy", kld_bin_xy},
      {"kld_bin_theta_deg", kld_bin_theta_deg},
      {"table_max_memory_mib", table_max_memory_mib},
      {"correct_xy", correct_xy},
      {"correct_heading_deg", correct_heading_deg},
  };
  for (const auto& [key, v] : positive) {
    if (!(v > 0) || !std::isfinite(v))
      reject(key, "must be a finite number > 0");
  }
  const std::pair<const char*, double> non_negative[] = {
      {"motion_xy_per_m", motion_xy_per_m},
      {"motion_xy_per_deg", motion_xy_per_deg},
      {"motion_theta_deg_per_m", motion_theta_deg_per_m},
      {"motion_theta_per_theta", motion_theta_per_theta},
      {"motion_min_sigma_xy", motion_min_sigma_xy},
      {"motion_min_sigma_theta_deg", motion_min_sigma_theta_deg},
  };
  for (const auto& [key, v] : non_negative) {
    if (!(v >= 0) || !std::isfinite(v))
      reject(key, "must be a finite number >= 0");
  }
  if (!(likelihood_power > 0 && likelihood_power <= 1))
    reject("likelihood_power", "must be in (0, 1]");
  if (!(resample_ess > 0 && resample_ess <= 1))
    reject("resample_ess", "must be in (0, 1]");
  if (kld) {
    if (resampling != Resampling::Multinomial)
      reject("resampling",
             "kld = true needs resampling = multinomial: MRPT's KLD sampling draws "
             "multinomially");
    if (kld_min_particles < 1 || kld_min_particles > kMaxParticles)
      reject("kld_min_particles", "must be in [1, " + std::to_string(kMaxParticles) + "]");
    if (kld_max_particles < kld_min_particles || kld_max_particles > kMaxParticles)
      reject("kld_max_particles",
             "must be in [kld_min_particles, " + std::to_string(kMaxParticles) + "]");
    if (!(kld_delta > 0 && kld_delta < 1))
      reject("kld_delta", "must be in (0, 1)");
    if (!(kld_epsilon > 0 && kld_epsilon < 1))
      reject("kld_epsilon", "must be in (0, 1)");
  }
  if (!(renewal_fraction >= 0 && renewal_fraction <= 1))
    reject("renewal_fraction", "must be in [0, 1]");
  if (!(alpha_slow > 0 && alpha_slow < 1))
    reject("alpha_slow", "must be in (0, 1)");
  if (!(alpha_fast > alpha_slow && alpha_fast <= 1))
    reject("alpha_fast", "must be in (alpha_slow, 1]");
  for (const auto& [key, v] : {std::pair{"localized_certainty", localized_certainty},
                               std::pair{"localized_match", localized_match}}) {
    if (!(v >= 0 && v <= 1))
      reject(key, "must be in [0, 1]");
  }
  if (!(localized_dispersion > 0))
    reject("localized_dispersion", "must be > 0");
  if (!(match_smoothing > 0 && match_smoothing <= 1))
    reject("match_smoothing", "must be in (0, 1]");
  if (relocalize_after < 1)
    reject("relocalize_after", "must be >= 1");
  if (table_headings < 4 || table_headings > 3600)
    reject("table_headings", "must be in [4, 3600]");
  if (found_cycles < 1)
    reject("found_cycles", "must be >= 1");
}

const config::SectionSchema<LocalizerOptions>& LocalizerOptions::schema() {
  using config::Range;
  using O = LocalizerOptions;
  static const config::SectionSchema<LocalizerOptions> s{
      "localizer",
      "Monte Carlo localization (MRPT particle filter) from odometry and range sensors",
      {
          {"enabled", &O::enabled, "", {}, "run the localizer on the robot's sensor frames"},
          {"particles", &O::particles, "", Range::between(1, kMaxParticles),
           "number of particles (the initial number with kld)"},
          {"global_particles", &O::global_particles, "", Range::between(0, kMaxParticles),
           "particles a global (re)initialisation draws, for kld to thin out; 0: derived from the "
           "map: one per (2 certainty_radius)^2 of the free area the robot fits in, at least "
           "particles, at most 160 000 / range sensors (an update within 5 ms)"},
          {"init",
           config::enum_member<&O::init>(),
           "",
           {},
           "local: Gaussian around init_pose; global: uniform over free "
           "cells",
           {"local", "global"}},
          {"init_pose",
           &O::init_pose,
           "m m deg",
           {},
           "initial pose 'x y theta_deg' for init = local (a wrong one tests re-localization)"},
          {"init_sigma_xy", &O::init_sigma_xy, "m", Range::above(0),
           "standard deviation of x and y around init_pose"},
          {"init_sigma_theta_deg", &O::init_sigma_theta_deg, "deg", Range::above(0),
           "standard deviation of the heading around init_pose"},
          {"motion_xy_per_m", &O::motion_xy_per_m, "m/m", Range::at_least(0),
           "motion model: x and y standard deviation per metre travelled"},
          {"motion_xy_per_deg", &O::motion_xy_per_deg, "m/deg", Range::at_least(0),
           "motion model: x and y standard deviation per degree turned"},
          {"motion_theta_deg_per_m", &O::motion_theta_deg_per_m, "deg/m", Range::at_least(0),
           "motion model: heading standard deviation per metre travelled"},
          {"motion_theta_per_theta", &O::motion_theta_per_theta, "deg/deg", Range::at_least(0),
           "motion model: heading standard deviation per degree turned"},
          {"motion_min_sigma_xy", &O::motion_min_sigma_xy, "m", Range::at_least(0),
           "motion model: least x and y standard deviation of an increment"},
          {"motion_min_sigma_theta_deg", &O::motion_min_sigma_theta_deg, "deg", Range::at_least(0),
           "motion model: least heading standard deviation of an increment"},
          {"likelihood_power", &O::likelihood_power, "", Range::between(0, 1),
           "exponent on each update's observation likelihood (MRPT powFactor); below 1 tempers "
           "readings that are not independent"},
          {"resampling",
           config::enum_member<&O::resampling>(),
           "",
           {},
           "MRPT resampling scheme",
           {"multinomial", "residual", "stratified", "systematic"}},
          {"resample_ess", &O::resample_ess, "fraction", Range::between(0, 1),
           "resample when the effective sample size falls below this share of the particles"},
          {"kld", &O::kld, "", {}, "adapt the particle count with Fox's KLD sampling (MRPT)"},
          {"kld_min_particles", &O::kld_min_particles, "", Range::between(1, kMaxParticles),
           "KLD: fewest particles"},
          {"kld_max_particles", &O::kld_max_particles, "", Range::between(1, kMaxParticles),
           "KLD: most particles"},
          {"kld_bin_xy", &O::kld_bin_xy, "m", Range::above(0), "KLD: bin size in x and y"},
          {"kld_bin_theta_deg", &O::kld_bin_theta_deg, "deg", Range::above(0),
           "KLD: bin size in heading"},
          {"kld_delta", &O::kld_delta, "", Range::open(0, 1), "KLD: 1 - confidence"},
          {"kld_epsilon", &O::kld_epsilon, "", Range::open(0, 1), "KLD: error bound"},
          {"renewal",
           config::enum_member<&O::renewal>(),
           "",
           {},
           "samples renewal while not localized: none, fixed (renewal_fraction, paper) or "
           "augmented (w_slow / w_fast)",
           {"none", "fixed", "augmented"}},
          {"renewal_fraction", &O::renewal_fraction, "fraction", Range::between(0, 1),
           "fixed renewal: share of particles redrawn uniformly each update while not localized"},
          {"alpha_slow", &O::alpha_slow, "", Range::open(0, 1),
           "augmented renewal: slow average of the observation likelihood"},
          {"alpha_fast", &O::alpha_fast, "", Range::open(0, 1),
           "augmented renewal: fast average of the observation likelihood"},
          {"cluster_radius", &O::cluster_radius, "m", Range::above(0),
           "particles within this of the densest spot form the dominant cluster"},
          {"certainty_radius", &O::certainty_radius, "m", Range::above(0),
           "certainty: weight within this distance of the estimate..."},
          {"certainty_heading_deg", &O::certainty_heading_deg, "deg", Range::above(0),
           "...and within this heading of it"},
          {"grouped_radius", &O::grouped_radius, "m", Range::above(0),
           "grouped: share of particles within this distance of the estimate"},
          {"match_sigmas", &O::match_sigmas, "", Range::above(0),
           "a reading matches the map at the estimate when within this many sigma of expected"},
          {"localized_certainty", &O::localized_certainty, "fraction", Range::between(0, 1),
           "localized needs at least this certainty..."},
          {"localized_dispersion", &O::localized_dispersion, "m", Range::above(0),
           "...at most this position dispersion..."},
          {"localized_match", &O::localized_match, "fraction", Range::between(0, 1),
           "...and at least this share of readings matching the map at the estimate"},
          {"match_smoothing", &O::match_smoothing, "", Range::between(0, 1),
           "weight of the newest update in the smoothed match the status uses (1: no "
           "smoothing)"},
          {"relocalize_after", &O::relocalize_after, "updates", Range::at_least(1),
           "once localized, this many updates in a row not localized restart localization: "
           "around the last good pose first (local_search), then over the whole map"},
          {"min_evidence", &O::min_evidence, "fraction", Range::between(0, 1),
           "an update in which fewer than this share of the readings see anything (a reading "
           "at max_range where the estimate expects nothing within range tells nothing: an open "
           "hall) neither confirms nor doubts a good pose, which then follows the odometry "
           "until the walls come back (0: every update counts)"},
          {"local_search",
           &O::local_search,
           "",
           {},
           "a pose lost after being localized is searched for around the last good pose, in a "
           "spread that grows with the distance travelled since (the odometry's error), for "
           "relocalize_after updates before a draw over the whole map"},
          {"filtered_in_match",
           config::enum_member<&O::filtered_in_match>(),
           "",
           {},
           "always: readings the distance filter left out count against the pose in the match "
           "(quickest to see a kidnap); when_most: only when it left out more than it kept, so "
           "that a large unmapped obstacle is not taken for a wrong pose",
           {"always", "when_most"}},
          {"filtered_match_share", &O::filtered_match_share, "", Range::between(0, 1),
           "with filtered_in_match = when_most: the share of a scan's readings the filter must "
           "leave out before they count against the pose (0.5: more left out than kept)"},
          {"probation_m", &O::probation_m, "m", Range::at_least(0),
           "a fix found from a global draw stays on probation until the robot has travelled "
           "this far localized: until then every reading the filter leaves out counts against "
           "the pose, as with filtered_in_match = always, because a wrong fix in a place like "
           "another (a parallel corridor) passes for an unmapped obstacle in view (0: none)"},
          {"table_headings", &O::table_headings, "", Range::between(4, 3600),
           "headings of the expected-range tables"},
          {"table_max_memory_mib", &O::table_max_memory_mib, "MiB", Range::above(0),
           "memory cap for the expected-range tables; coarser tables are built to fit"},
          {"table_cache",
           config::enum_member<&O::table_cache>(),
           "",
           {},
           "where expected-range tables are kept between runs (a large map's take tens of "
           "seconds to build): user: $XDG_CACHE_HOME/hycar, else ~/.cache/hycar, unless the "
           "environment sets HYCAR_TABLE_CACHE=off (hycar --no-table-cache); off: nowhere; dir: "
           "table_cache_dir",
           {"user", "off", "dir"}},
          {"table_cache_dir",
           &O::table_cache_dir,
           "",
           {},
           "with table_cache = dir: the directory, relative to the working directory"},
          {"correct_xy", &O::correct_xy, "m", Range::above(0),
           "scoring: an estimate within this distance of the truth..."},
          {"correct_heading_deg", &O::correct_heading_deg, "deg", Range::above(0),
           "...and this heading is correct"},
          {"found_cycles", &O::found_cycles, "cycles", Range::at_least(1),
           "scoring: found = correct for at least this many cycles in a row"},
      }};
  return s;
}

}  // namespace hycar::localizer
