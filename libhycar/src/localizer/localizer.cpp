#include "hycar/localizer/localizer.h"

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/poses/CPose2D.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "hycar/core/input_error.h"
#include "hycar/localizer/expected_range_table.h"
#include "hycar/localizer/table_cache.h"
#include "hycar/maps/grid_map.h"

namespace hycar::localizer {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
// Above this share of the particles off the map after a motion, the robot is taken to be blocked
// (Localizer::update). A cloud that tracks a moving robot loses a few particles to the walls
// beside it; one that follows wheels spinning against a wall loses all of them.
constexpr double kBlockedShare = 0.9;

// MRPT's particle filter draws from the calling thread's generator. Swapping our own in for
// the duration of a call gives this localizer a generator of its own: its draws depend only on
// its seed, whatever else runs in the thread.
class GeneratorScope {
 public:
  explicit GeneratorScope(mrpt::random::CRandomGenerator& own) : own_(own) {
    std::swap(own_, mrpt::random::getRandomGenerator());
  }
  ~GeneratorScope() { std::swap(own_, mrpt::random::getRandomGenerator()); }
  GeneratorScope(const GeneratorScope&) = delete;
  GeneratorScope& operator=(const GeneratorScope&) = delete;

 private:
  mrpt::random::CRandomGenerator& own_;
};

int count_kinds(const std::vector<RangeSensorMount>& sensors) {
  int kinds = 0;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    bool seen = false;
    for (std::size_t j = 0; j < i && !seen; ++j) {
      seen = same_kind(sensors[j], sensors[i]);
    }
    kinds += seen ? 0 : 1;
  }
  return std::max(kinds, 1);
}

ObservationModel::OracleFactory table_factory(const LocalizerOptions& o, const maps::GridMap& grid,
                                              int kinds) {
  const auto cap =
      static_cast<std::size_t>(o.table_max_memory_mib * 1048576.0 / static_cast<double>(kinds));
  const int headings = o.table_headings;
  const std::filesystem::path cache = table_cache_directory(o);
  return [&grid, cap, headings, cache](double aperture, double, double max_range) {
    return ExpectedRangeTable::shared(grid, aperture, max_range, headings, cap, cache);
  };
}

mrpt::bayes::CParticleFilter::TParticleResamplingAlgorithm resampling_of(Resampling r) {
  using PF = mrpt::bayes::CParticleFilter;
  switch (r) {
    case Resampling::Multinomial:
      return PF::prMultinomial;
    case Resampling::Residual:
      return PF::prResidual;
    case Resampling::Stratified:
      return PF::prStratified;
    case Resampling::Systematic:
      return PF::prSystematic;
  }
  return PF::prSystematic;
}

// Readings one update may weigh within 5 ms: about 25 ns each on the benchmark's machine
// ("localizer: one update in office.dxf at 5 cm": 1000 particles x 16 sonars in 0.4 ms), with
// room for the rest of the update.
constexpr double kGlobalReadingsPerUpdate = 160000;

// A global draw's particles: one per square of twice the certainty radius (a particle within
// the radius of the truth is what a draw needs) over the free area the robot fits in, at least
// `particles`, and no more than an update can weigh in time.
int global_draw_size(double free_area, int sensors, const LocalizerOptions& o) {
  const double per_square = free_area / std::pow(2 * o.certainty_radius, 2);
  const double cap = std::max<double>(o.particles, kGlobalReadingsPerUpdate / sensors);
  return static_cast<int>(std::clamp(std::ceil(per_square), double(o.particles), cap));
}

std::uint32_t fold_seed(std::uint64_t seed) {
  return static_cast<std::uint32_t>(seed ^ (seed >> 32));
}

}  // namespace

Localizer::Localizer(const LocalizerOptions& options, const SonarModelOptions& model_options,
                     const maps::GridMap& grid, std::vector<RangeSensorMount> sensors,
                     std::uint64_t seed)
    : Localizer(options, model_options, grid, sensors, seed,
                table_factory(options, grid, count_kinds(sensors))) {}

Localizer::Localizer(const LocalizerOptions& options, const SonarModelOptions& model_options,
                     const maps::GridMap& grid, std::vector<RangeSensorMount> sensors,
                     std::uint64_t seed, const ObservationModel::OracleFactory& oracles)
    : options_(options), model_options_(model_options), grid_(grid), rng_(fold_seed(seed)) {
  options_.validate();
  model_options.validate();
  if (sensors.empty())
    throw InputError({.section = "localizer"}, "the robot has no range sensor to localize with");
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      if (grid.is_cspace_free(cx, cy))
        free_cells_.push_back(static_cast<std::uint32_t>(grid.index(cx, cy)));
    }
  }
  if (free_cells_.empty())
    throw InputError({.section = "localizer"},
                     "the map has no free cell the robot fits in: nowhere to localize");
  global_draw_ = options_.global_particles > 0
                     ? options_.global_particles
                     : global_draw_size(free_cells_.size() * grid.resolution() * grid.resolution(),
                                        static_cast<int>(sensors.size()), options_);
  model_ = std::make_unique<ObservationModel>(std::move(sensors), model_options, oracles);
  pdf_ = std::make_unique<SonarMcl>(*model_);
  pdf_->report_mean_likelihood(options_.renewal == Renewal::Augmented);

  auto& pf = filter_.m_options;
  pf.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
  pf.resamplingMethod = resampling_of(options_.resampling);
  pf.BETA = options_.resample_ess;
  pf.powFactor = options_.likelihood_power;
  pf.adaptiveSampleSize = options_.kld;
  auto& kld = pdf_->options.KLD_params;
  kld.KLD_binSize_XY = options_.kld_bin_xy;
  kld.KLD_binSize_PHI = options_.kld_bin_theta_deg * kDeg;
  kld.KLD_delta = options_.kld_delta;
  kld.KLD_epsilon = options_.kld_epsilon;
  kld.KLD_minSampleSize = static_cast<unsigned>(options_.kld_min_particles);
  kld.KLD_maxSampleSize = static_cast<unsigned>(options_.kld_max_particles);

  if (options_.init == InitMode::Global)
    initialize_global();
  else
    initialize_local(options_.initial_pose());
}

void Localizer::initialize_global() {
  GeneratorScope generator(rng_);
  draw_global();
}

void Localizer::initialize_local(const LocalizerOptions::Pose& pose) {
  GeneratorScope generator(rng_);
  draw_local(pose);
}

Localizer::~Localizer() = default;

mrpt::math::TPose2D Localizer::uniform_free_pose() {
  auto& rng = mrpt::random::getRandomGenerator();
  const std::uint32_t cell =
      free_cells_[rng.drawUniform32bit() % static_cast<std::uint32_t>(free_cells_.size())];
  const int cx = static_cast<int>(cell % static_cast<std::uint32_t>(grid_.width()));
  const int cy = static_cast<int>(cell / static_cast<std::uint32_t>(grid_.width()));
  const double r = grid_.resolution();
  return {grid_.x_min() + (cx + rng.drawUniform(0.0, 1.0)) * r,
          grid_.y_min() + (cy + rng.drawUniform(0.0, 1.0)) * r,
          rng.drawUniform(-std::numbers::pi, std::numbers::pi)};
}

void Localizer::draw_global() {
  // Particles over the whole map read the tables where their sensors stand: the update fills
  // those samples on all cores (SonarMcl::update_weights), a small part of a large floor's.
  match_fresh_ = true;
  pdf_->reset(static_cast<std::size_t>(global_draw_), [this] { return uniform_free_pose(); });
  trusted_ = false;
  bad_streak_ = 0;
  w_slow_ = w_fast_ = 0;
  probation_left_ = options_.probation_m;
}

void Localizer::draw_local(const LocalizerOptions::Pose& pose) {
  match_fresh_ = true;
  const int cx = grid_.cell_x(pose.x), cy = grid_.cell_y(pose.y);
  std::ostringstream where;
  where << "(" << pose.x << ", " << pose.y << ")";
  if (cx < 0 || cy < 0 || cx >= grid_.width() || cy >= grid_.height())
    throw InputError({.section = "localizer", .key = "init_pose"},
                     "initial position " + where.str() + " is outside the map");
  if (!grid_.is_free(cx, cy))
    throw InputError({.section = "localizer", .key = "init_pose"},
                     "initial position " + where.str() + " is inside an obstacle or wall");
  auto& rng = mrpt::random::getRandomGenerator();
  // Braced: x, y and then the heading drawn, in that order.
  pdf_->reset(static_cast<std::size_t>(options_.particles), [&] {
    return mrpt::math::TPose2D{
        pose.x + options_.init_sigma_xy * rng.drawGaussian1D_normalized(),
        pose.y + options_.init_sigma_xy * rng.drawGaussian1D_normalized(),
        mrpt::math::wrapToPi(pose.theta + options_.init_sigma_theta_deg * kDeg *
                                              rng.drawGaussian1D_normalized())};
  });
  // Told where it is: a pose that the readings then contradict is a wrong pose to recover from.
  trusted_ = true;
  bad_streak_ = 0;
  w_slow_ = w_fast_ = 0;
  probation_left_ = 0;
}

void Localizer::draw_search() {
  match_fresh_ = true;
  const double travelled = travelled_since_good_;
  const double sigma_xy = std::max(options_.init_sigma_xy, options_.localized_dispersion) +
                          options_.motion_xy_per_m * travelled;
  const double sigma_theta =
      (options_.init_sigma_theta_deg + options_.motion_theta_deg_per_m * travelled) * kDeg;
  const mrpt::math::TPose2D at = *last_good_;
  auto& rng = mrpt::random::getRandomGenerator();
  pdf_->reset(static_cast<std::size_t>(options_.particles), [&] {
    return mrpt::math::TPose2D{
        at.x + sigma_xy * rng.drawGaussian1D_normalized(),
        at.y + sigma_xy * rng.drawGaussian1D_normalized(),
        mrpt::math::wrapToPi(at.phi + sigma_theta * rng.drawGaussian1D_normalized())};
  });
  // Still trusted: when the search finds nothing either, the next streak draws over the map.
  bad_streak_ = 0;
  searched_ = true;
  w_slow_ = w_fast_ = 0;
}

void Localizer::renew(int count) {
  const auto& particles = pdf_->cloud();
  if (count <= 0 || particles.empty())
    return;
  double mean_w = 0;
  for (const auto& p : particles)
    mean_w += std::exp(p.log_w);
  const double log_w = std::log(mean_w / static_cast<double>(particles.size()));
  auto& rng = mrpt::random::getRandomGenerator();
  const auto n = static_cast<std::uint32_t>(particles.size());
  for (int j = 0; j < count; ++j) {
    const std::size_t index = rng.drawUniform32bit() % n;
    pdf_->replace(index, uniform_free_pose(), log_w);
  }
  state_.renewed = count;
}

void Localizer::filter_step(const Odometry& odometry, const std::vector<RangeReading>& readings) {
  // MRPT's Gaussian odometry model. Its Thrun model is not usable here: it hands the filter a
  // particle set with unnormalised weights, from which every draw returns the first sample, so
  // all particles would move alike.
  mrpt::obs::CActionRobotMovement2D::TMotionModelOptions mm;
  mm.modelSelection = mrpt::obs::CActionRobotMovement2D::mmGaussian;
  auto& g = mm.gaussianModel;
  g.a1 = options_.motion_xy_per_m;
  g.a2 = options_.motion_xy_per_deg / kDeg;
  g.a3 = options_.motion_theta_deg_per_m * kDeg;
  g.a4 = options_.motion_theta_per_theta;
  g.minStdXY = options_.motion_min_sigma_xy;
  g.minStdPHI = options_.motion_min_sigma_theta_deg * kDeg;
  mrpt::obs::CActionRobotMovement2D motion;
  motion.motionModelConfiguration = mm;
  motion.computeFromOdometry(mrpt::poses::CPose2D(odometry.dx, odometry.dy, odometry.dtheta), mm);
  mrpt::obs::CActionCollection actions;
  actions.insert(motion);

  const bool run_filter = state_.localized || model_options_.filter_when == FilterWhen::Always;
  pdf_->set_readings(readings, run_filter, model_options_.gamma);
  filter_.executeOn(*pdf_, &actions, nullptr);
}

bool Localizer::motion_blocked() const {
  const SonarMcl::UpdateReport& report = pdf_->last_update();
  const auto scored = static_cast<double>(pdf_->size());
  return !report.mounts.empty() && static_cast<double>(report.off_map) > kBlockedShare * scored;
}

const LocalizerState& Localizer::update(const Odometry& odometry,
                                        const std::vector<RangeReading>& readings) {
  GeneratorScope generator(rng_);
  // Wheels that spin against a wall count a motion the robot does not make. Moved by it, the
  // whole cloud would stand in the wall, where every particle scores alike, and march on
  // through it with the odometry. When nearly all of it lands off the map, the robot is taken
  // to be blocked: the cloud goes back and is moved by no motion instead. It costs a copy of
  // the particles per update, and a second update in the cycles that are blocked.
  previous_ = pdf_->cloud();
  filter_step(odometry, readings);
  state_.blocked = motion_blocked();
  if (state_.blocked) {
    pdf_->restore(previous_);
    filter_step({}, readings);
  }
  const SonarMcl::UpdateReport& report = pdf_->last_update();
  const bool scored = !report.mounts.empty();

  travelled_since_good_ += std::hypot(odometry.dx, odometry.dy);
  // The state describes the cloud the observation shaped; particles renewed after it only
  // enter the next update, where the readings weigh them like any other.
  refresh_state(scored);
  if (state_.localized)
    probation_left_ -= std::hypot(odometry.dx, odometry.dy);
  state_.renewed = 0;
  if (scored && options_.renewal == Renewal::Augmented) {
    const double w = report.mean_likelihood;
    if (w_slow_ == 0) {
      w_slow_ = w_fast_ = w;
    } else {
      w_slow_ += options_.alpha_slow * (w - w_slow_);
      w_fast_ += options_.alpha_fast * (w - w_fast_);
    }
    const double share = w_slow_ > 0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
    renew(static_cast<int>(std::lround(share * static_cast<double>(pdf_->size()))));
  } else if (scored && options_.renewal == Renewal::Fixed && !state_.localized &&
             !state_.relocalizing && !state_.searching) {
    renew(static_cast<int>(
        std::lround(options_.renewal_fraction * static_cast<double>(pdf_->size()))));
  }
  ++state_.update;
  return state_;
}

void Localizer::refresh_state(bool scored) {
  std::vector<WeightedPose> cloud;
  cloud.reserve(pdf_->size());
  // Resampling leaves every log-weight at 0: no exponential to take then.
  for (const auto& p : pdf_->cloud())
    cloud.push_back({p.d, p.log_w == 0 ? 1.0 : std::exp(p.log_w)});
  state_.estimate =
      estimate_pose(cloud, {.cluster_radius = options_.cluster_radius,
                            .certainty_radius = options_.certainty_radius,
                            .certainty_heading = options_.certainty_heading_deg * kDeg,
                            .grouped_radius = options_.grouped_radius});
  state_.particles = static_cast<int>(pdf_->size());
  state_.filtered.clear();
  const SonarMcl::UpdateReport& report = pdf_->last_update();
  if (scored) {
    int kept = 0, matching = 0, seeing = 0;
    for (std::size_t i = 0; i < report.mounts.size(); ++i) {
      const int mount = report.mounts[i];
      const SonarModel& model = model_->model(mount);
      const double r = report.ranges[i];
      if (!report.keep[i]) {
        const RangeSensorMount& s = model_->mounts()[mount];
        const auto& e = state_.estimate.pose;
        const double c = std::cos(e.phi), sn = std::sin(e.phi);
        const double heading = e.phi + s.theta;
        state_.filtered.push_back({s.id, r, report.p_short[i],
                                   e.x + c * s.x - sn * s.y + r * std::cos(heading),
                                   e.y + sn * s.x + c * s.y + r * std::sin(heading)});
        continue;
      }
      const double expected = model_->expected(mount, state_.estimate.pose);
      const bool both_max = model.is_max_reading(r) &&
                            expected >= model.max_range() - model.options().max_range_tolerance;
      const bool near =
          std::abs(r - expected) <= options_.match_sigmas * model.options().sigma(expected);
      ++kept;
      matching += (both_max || near) ? 1 : 0;
      seeing += both_max ? 0 : 1;
    }
    // What the filter left out is a reading the map does not explain here, but also what an
    // unmapped obstacle in view looks like (LocalizerOptions::filtered_in_match).
    const int filtered = static_cast<int>(state_.filtered.size());
    // A reading the filter left out saw something the map does not explain: evidence too.
    state_.evidence =
        kept + filtered > 0 ? static_cast<double>(seeing + filtered) / (kept + filtered) : 0.0;
    state_.on_probation = probation_left_ > 0;
    const bool count_filtered = options_.filtered_in_match == FilteredInMatch::Always ||
                                state_.on_probation ||
                                filtered > options_.filtered_match_share * (kept + filtered);
    const int scored_readings = count_filtered ? kept + filtered : kept;
    if (scored_readings > 0) {
      state_.match = static_cast<double>(matching) / scored_readings;
      // One scan can be unlucky (a corner, an obstacle passing); the status follows the
      // smoothed share so that it does not flip with every update.
      state_.match_smoothed =
          state_.update == 0 || match_fresh_
              ? state_.match
              : state_.match_smoothed +
                    options_.match_smoothing * (state_.match - state_.match_smoothed);
      match_fresh_ = false;
    }
  }
  const bool was_localized = state_.localized;
  state_.localized = state_.estimate.certainty >= options_.localized_certainty &&
                     state_.estimate.dispersion_xy <= options_.localized_dispersion &&
                     state_.match_smoothed >= options_.localized_match;
  // In an open hall most readings are at max_range where the estimate expects nothing within
  // range: the cloud spreads with the motion, and nothing says the pose is wrong. A good pose
  // then follows the odometry, neither confirmed nor doubted, until the walls come back.
  const bool no_evidence = scored && state_.evidence < options_.min_evidence;
  state_.held = no_evidence && trusted_ && was_localized && !state_.localized;
  state_.localized = state_.localized || state_.held;
  state_.relocalizing = false;
  state_.searching = false;
  if (state_.localized) {
    trusted_ = true;
    bad_streak_ = 0;
    if (!state_.held) {
      last_good_ = state_.estimate.pose;
      travelled_since_good_ = 0;
      searched_ = false;
    }
  } else if (trusted_ && scored && !no_evidence && ++bad_streak_ >= options_.relocalize_after) {
    if (options_.local_search && last_good_ && !searched_) {
      draw_search();
      state_.searching = true;
    } else {
      draw_global();
      state_.relocalizing = true;
      ++state_.relocalizations;
    }
  }
}

}  // namespace hycar::localizer
