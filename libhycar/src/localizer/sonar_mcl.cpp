#include "hycar/localizer/sonar_mcl.h"

#include <mrpt/bayes/CParticleFilterCapable.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/slam/PF_aux_structs.h>

// MRPT's implementation header names this unqualified, as MRPT's own sources include it after
// their using-directives.
namespace mrpt::slam {
using mrpt::bayes::INVALID_LIKELIHOOD_VALUE;
}
#include <mrpt/slam/PF_implementations.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "hycar/localizer/distance_filter.h"
#include "hycar/localizer/expected_range_table.h"
#include "hycar/localizer/pose_increment_sampler.h"

// Defined in MRPT for its 2-D localization; declared here so that the KLD loop instantiated
// below uses it rather than the undefined primary template.
namespace mrpt::slam {
template <>
void KLF_loadBinFromParticle(detail::TPoseBin2D& outBin, const TKLDParams& opts,
                             const CMonteCarloLocalization2D::CParticleDataContent* current,
                             const mrpt::math::TPose3D* new_pose);
}  // namespace mrpt::slam

namespace hycar::localizer {
namespace {

// A particle whose pose is not in free space cannot have produced any reading; scoring it as
// if every reading were at the model's floor would let it survive next to good ones.
constexpr double kOffMapLogLikelihood = -50.0;

// Mixture terms scored per pass: 80 KB of scratch, which stays in the L2 cache.
constexpr std::size_t kChunkCells = 4096;

}  // namespace

SonarMcl::SonarMcl(const ObservationModel& model) : model_(model) {}

double SonarMcl::getW(std::size_t i) const {
  return m_particles.at(i).log_w;
}

void SonarMcl::setW(std::size_t i, double w) {
  m_particles.at(i).log_w = w;
}

double SonarMcl::normalizeWeights(double* out_max_log_w) {
  if (m_particles.empty())
    return 0;
  double min_w = m_particles.front().log_w, max_w = min_w;
  for (const auto& p : m_particles) {
    max_w = std::max(max_w, p.log_w);
    min_w = std::min(min_w, p.log_w);
  }
  for (auto& p : m_particles)
    p.log_w -= max_w;
  if (out_max_log_w)
    *out_max_log_w = max_w;
  return std::exp(max_w - min_w);
}

double SonarMcl::ESS() const {
  // 1 / (M sum (w_k / S)^2) written as S^2 / (M sum w_k^2): one exponential per particle.
  double sum = 0, squares = 0;
  for (const auto& p : m_particles) {
    const double w = std::exp(p.log_w);
    sum += w;
    squares += w * w;
  }
  return squares == 0 ? 0.0 : sum * sum / (static_cast<double>(m_particles.size()) * squares);
}

void SonarMcl::performSubstitution(const std::vector<std::size_t>& indices) {
  sorted_ = indices;
  // Systematic and stratified resampling give them sorted already.
  if (!std::is_sorted(sorted_.begin(), sorted_.end()))
    std::sort(sorted_.begin(), sorted_.end());
  resampled_.resize(sorted_.size());
  auto out = resampled_.begin();
  for (const std::size_t i : sorted_)
    *out++ = m_particles.at(i);
  std::swap(m_particles, resampled_);
}

void SonarMcl::reset(std::size_t count, const std::function<mrpt::math::TPose2D()>& draw) {
  m_particles.resize(count);
  for (auto& p : m_particles) {
    p.d = draw();
    p.log_w = 0;
  }
}

void SonarMcl::replace(std::size_t index, const mrpt::math::TPose2D& pose, double log_w) {
  auto& p = m_particles.at(index);
  p.d = pose;
  p.log_w = log_w;
}

void SonarMcl::set_readings(const std::vector<RangeReading>& readings, bool run_filter,
                            double gamma) {
  pending_ = readings;
  run_filter_ = run_filter;
  gamma_ = gamma;
}

void SonarMcl::prediction_and_update_pfStandardProposal(
    const mrpt::obs::CActionCollection* action, const mrpt::obs::CSensoryFrame*,
    const mrpt::bayes::CParticleFilter::TParticleFilterOptions& options) {
  // MRPT's own prediction when the sample size adapts: its KLD loop draws, moves and bins.
  if (options.adaptiveSampleSize)
    PF_SLAM_implementation_pfStandardProposal<mrpt::slam::detail::TPoseBin2D>(
        action, nullptr, options, this->options.KLD_params);
  else if (action)
    move_particles(*action);
  update_weights(options.powFactor);
}

void SonarMcl::move_particles(const mrpt::obs::CActionCollection& action) {
  // Composed in 2-D: MRPT's fixed-size loop turns every particle and increment into a 3-D pose
  // (rotation matrices, then atan2 back to the yaw), which cost a quarter of a whole update.
  const auto movement = action.getBestMovementEstimation();
  if (!movement || !movement->poseChange)
    throw std::logic_error("SonarMcl: the action holds no 2-D robot movement");
  const auto compose = [](mrpt::math::TPose2D& p, double dx, double dy, double dphi) {
    const double c = std::cos(p.phi), s = std::sin(p.phi);
    p.x += c * dx - s * dy;
    p.y += s * dx + c * dy;
    // One increment seldom leaves (-pi, pi]: the fmod only when it does.
    const double phi = p.phi + dphi;
    p.phi = std::abs(phi) < std::numbers::pi ? phi : mrpt::math::wrapToPi(phi);
  };
  if (const auto* gaussian =
          dynamic_cast<const mrpt::poses::CPosePDFGaussian*>(movement->poseChange.get())) {
    PoseIncrementSampler sampler(*gaussian);
    auto& generator = mrpt::random::getRandomGenerator();
    for (auto& p : m_particles) {
      const PoseIncrementSampler::Increment d = sampler.draw(generator);
      compose(p.d, d.x, d.y, d.phi);
    }
    return;
  }
  m_movementDrawer.setPosePDF(*movement->poseChange);
  mrpt::poses::CPose2D increment;
  for (auto& p : m_particles) {
    m_movementDrawer.drawSample(increment);
    compose(p.d, increment.x(), increment.y(), increment.phi());
  }
}

void SonarMcl::update_weights(double power) {
  report_ = UpdateReport{};
  for (const RangeReading& r : pending_) {
    const int m = model_.mount_index(r.sensor_id);
    if (m >= 0 && std::isfinite(r.range)) {
      report_.mounts.push_back(m);
      report_.ranges.push_back(r.range);
    }
  }
  pending_.clear();
  const std::size_t n = report_.mounts.size();
  report_.keep.assign(n, true);
  report_.p_short.assign(n, 0.0);
  if (n == 0)
    return;

  const std::size_t count = m_particles.size();
  expected_.resize(count * n);
  prior_.resize(count);
  off_map_.assign(count, 0);
  double max_log_w = -std::numeric_limits<double>::infinity();
  for (const auto& p : m_particles)
    max_log_w = std::max(max_log_w, p.log_w);
  // Per reading, what the particle loop needs, looked up once.
  struct Sensor {
    const RangeOracle* oracle;
    const ExpectedRangeTable* table;  // the oracle, when it is a table: no virtual call
    double x, y, theta;
  };
  std::vector<Sensor> sensors(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RangeSensorMount& mount = model_.mounts()[report_.mounts[i]];
    const RangeOracle* oracle = &model_.oracle(report_.mounts[i]);
    sensors[i] = {oracle, dynamic_cast<const ExpectedRangeTable*>(oracle), mount.x, mount.y,
                  mount.theta};
  }
  // Where each particle's sensors stand, once: the tables are prepared for those positions and
  // then looked up at them.
  sensor_at_.clear();
  sensor_at_.reserve(m_particles.size() * n);
  for (const auto& particle : m_particles) {
    const mrpt::math::TPose2D& pose = particle.d;
    const double c = std::cos(pose.phi), s = std::sin(pose.phi);
    for (const Sensor& m : sensors)
      sensor_at_.emplace_back(pose.x + c * m.x - s * m.y, pose.y + s * m.x + c * m.y);
  }
  // Tables fill their samples on demand: the samples this update's sensors read are filled
  // first, on all cores (a global draw's particles stand on thousands of them).
  std::vector<const ExpectedRangeTable*> tables;
  for (const Sensor& m : sensors) {
    if (m.table && !m.table->complete() &&
        std::find(tables.begin(), tables.end(), m.table) == tables.end())
      tables.push_back(m.table);
  }
  for (const ExpectedRangeTable* table : tables) {
    std::vector<mrpt::math::TPoint2D> at;
    at.reserve(sensor_at_.size());
    for (std::size_t j = 0; j < sensor_at_.size(); ++j) {
      if (sensors[j % n].table == table)
        at.push_back(sensor_at_[j]);
    }
    table->prepare(at);
  }
  // Particles by iterator: m_particles is a deque, where indexing costs a division.
  std::size_t k = 0;
  for (const auto& particle : m_particles) {
    const mrpt::math::TPose2D& pose = particle.d;
    // After a resampling every weight is the same: no exponential to take.
    const double log_prior = particle.log_w - max_log_w;
    prior_[k] = log_prior == 0 ? 1.0 : std::exp(log_prior);
    float* out = expected_.data() + k * n;
    const mrpt::math::TPoint2D* at = sensor_at_.data() + k * n;
    bool off = false;
    for (std::size_t i = 0; i < n; ++i) {
      const Sensor& m = sensors[i];
      const double e = m.table ? m.table->lookup(at[i].x, at[i].y, pose.phi + m.theta)
                               : m.oracle->expected(at[i].x, at[i].y, pose.phi + m.theta);
      // The oracle answers 0 only outside free space; a sensor mounted off the body's centre
      // may still stand in free space when the centre does not, so test every mount.
      off = off || e <= 0;
      out[i] = static_cast<float>(e);
    }
    off_map_[k++] = off ? 1 : 0;
    report_.off_map += off ? 1 : 0;
  }

  std::vector<const SonarModel*> models(n);
  for (std::size_t i = 0; i < n; ++i)
    models[i] = &model_.model(report_.mounts[i]);
  if (run_filter_) {
    FilterDecision d =
        distance_filter(report_.ranges, expected_.data(), prior_.data(), count, models, gamma_);
    report_.keep = std::move(d.keep);
    report_.p_short = std::move(d.p_short);
    report_.filtered = true;
  }

  // The readings that enter the weights, with what they need, so that the particle loop does
  // not test every reading again for every particle.
  prepared_.clear();
  used_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (report_.keep[i]) {
      prepared_.push_back(models[i]->prepare(report_.ranges[i]));
      used_.push_back({models[i], i});
    }
  }
  const std::size_t used = used_.size();
  if (used == 0)
    return;
  // Robots mostly carry one kind of range sensor: then the model is fixed for the whole loop
  // and its parameters stay in registers instead of being reloaded for every reading.
  bool one_model = true;
  for (const UsedReading& u : used_)
    one_model = one_model && u.model == used_.front().model;
  // In chunks of particles, three passes each: the mixture's terms for every particle and
  // reading; all the exponentials at once, which Eigen vectorises; the product per particle. A
  // call to expf inside the product loop spilled the registers around every call: 3 % of an
  // update. The chunks keep the terms in cache when tens of thousands of particles score a
  // scan, as at the start of a global localization.
  const std::size_t chunk = std::max<std::size_t>(1, kChunkCells / used);
  exponent_.resize(chunk * used);
  hit_.resize(chunk * used);
  rest_.resize(chunk * used);
  const auto split = [&](std::size_t begin, std::size_t end, const auto& model_of) {
    // Written through restrict pointers: a double stored into hit_ or rest_ might otherwise
    // be a field of the model, which then would be reloaded for every reading.
    float* __restrict exponent = exponent_.data();
    double* __restrict hit = hit_.data();
    double* __restrict rest = rest_.data();
    std::size_t c = 0;
    for (std::size_t p = begin; p < end; ++p) {
      const float* e = expected_.data() + p * n;
      for (std::size_t j = 0; j < used; ++j, ++c) {
        const SonarModel::Terms t = model_of(j).terms(prepared_[j], e[used_[j].reading]);
        exponent[c] = t.exponent;
        hit[c] = t.hit;
        rest[c] = t.rest;
      }
    }
  };
  const SonarModel& first = *used_.front().model;

  double weighted = 0, prior_sum = 0;
  auto particle = m_particles.begin();
  for (std::size_t begin = 0; begin < count; begin += chunk) {
    const std::size_t end = std::min(count, begin + chunk);
    if (one_model)
      split(begin, end, [&](std::size_t) -> const SonarModel& { return first; });
    else
      split(begin, end, [&](std::size_t j) -> const SonarModel& { return *used_[j].model; });
    Eigen::Map<Eigen::ArrayXf> gaussian(exponent_.data(),
                                        static_cast<Eigen::Index>((end - begin) * used));
    gaussian = gaussian.exp();
    for (std::size_t p = begin; p < end; ++p, ++particle) {
      double log_lik = kOffMapLogLikelihood;
      if (!off_map_[p]) {
        // One log per particle rather than one per reading: the product of a scan's
        // likelihoods (each of order 0.01..100) stays in double range for dozens of readings.
        double product = 1;
        log_lik = 0;
        const std::size_t from = (p - begin) * used;
        for (std::size_t c = from; c < from + used; ++c) {
          product *= hit_[c] * exponent_[c] + rest_[c];
          // Long scans (hundreds of laser beams) would leave double range; fold into the log
          // sum long before.
          if (product < 1e-200 || product > 1e200) {
            log_lik += std::log(product);
            product = 1;
          }
        }
        log_lik += std::log(product);
      }
      particle->log_w += power * log_lik;
      if (want_mean_likelihood_) {
        weighted += prior_[p] * std::exp(log_lik / static_cast<double>(used));
        prior_sum += prior_[p];
      }
    }
  }
  report_.mean_likelihood = prior_sum > 0 ? weighted / prior_sum : 0.0;
}

}  // namespace hycar::localizer
