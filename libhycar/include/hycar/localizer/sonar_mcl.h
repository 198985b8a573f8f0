#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/slam/CMonteCarloLocalization2D.h>

#include <functional>
#include <vector>

#include "hycar/localizer/observation_model.h"
#include "hycar/localizer/range_sensor_mount.h"

namespace hycar::localizer {

// MRPT's 2-D Monte Carlo localization with our observation update. MRPT keeps the particles,
// normalises and resamples (CParticleFilter::executeOn) and, with Fox's KLD adaptive sample
// size, draws the motion; at a fixed size the motion is drawn here (PoseIncrementSampler). The
// update stage scores range readings with the beam mixture against expected ranges from the
// observation model and leaves out what Fox's distance filter calls short.
//
// Every draw comes from MRPT's thread-local generator; callers that need reproducible runs seed
// it (the Localizer swaps its own generator in for every update).
class SonarMcl : public mrpt::slam::CMonteCarloLocalization2D {
 public:
  explicit SonarMcl(const ObservationModel& model);

  // Readings for the next update; unknown sensor ids are ignored. With run_filter the distance
  // filter decides, at threshold gamma, which readings enter the weights.
  void set_readings(const std::vector<RangeReading>& readings, bool run_filter, double gamma);

  // What the last update did with its readings.
  struct UpdateReport {
    std::vector<int> mounts;      // mount index per reading used
    std::vector<double> ranges;   // the readings, in that order
    std::vector<bool> keep;       // entered the weights
    std::vector<double> p_short;  // distance filter's P_short (0 when it did not run)
    bool filtered = false;        // the distance filter ran
    // Prior-weighted mean over particles of the per-reading geometric mean likelihood; the
    // augmented-MCL renewal averages it. 0 unless asked for (an exponential per particle).
    double mean_likelihood = 0;
    // Particles scored whose pose, or one of whose sensors, was not in free space.
    std::size_t off_map = 0;
  };
  void report_mean_likelihood(bool on) { want_mean_likelihood_ = on; }

  // The cloud, which MRPT's base keeps in its public m_particles. Outside this class it is read
  // through cloud() and changed only through the three calls below, so that the scratch kept
  // for it here never meets a cloud changed behind its back.
  using Cloud = decltype(mrpt::slam::CMonteCarloLocalization2D::m_particles);
  const Cloud& cloud() const { return m_particles; }
  // A new cloud of `count` particles at the poses `draw` returns, in turn, equally weighted.
  void reset(std::size_t count, const std::function<mrpt::math::TPose2D()>& draw);
  // Particle `index` moved to `pose`, with log-weight `log_w`.
  void replace(std::size_t index, const mrpt::math::TPose2D& pose, double log_w);
  // A cloud taken with cloud() put back as it was.
  void restore(const Cloud& cloud) { m_particles = cloud; }
  const UpdateReport& last_update() const { return report_; }

  // MRPT's CRTP base reaches the particles through a dynamic_cast on every access, in the
  // loop conditions too, which cost a tenth of an update; these read them directly, with the
  // base's semantics.
  double getW(std::size_t i) const override;
  void setW(std::size_t i, double w) override;
  std::size_t particlesCount() const override { return m_particles.size(); }
  double normalizeWeights(double* out_max_log_w = nullptr) override;
  double ESS() const override;
  // The new set from the resampled indices, in ascending index order as the base builds it,
  // into a container kept between updates.
  void performSubstitution(const std::vector<std::size_t>& indices) override;

  void prediction_and_update_pfStandardProposal(
      const mrpt::obs::CActionCollection* action, const mrpt::obs::CSensoryFrame* observation,
      const mrpt::bayes::CParticleFilter::TParticleFilterOptions& options) override;

 private:
  // Fixed sample size: every particle moved by its own draw from the action's motion model.
  void move_particles(const mrpt::obs::CActionCollection& action);
  // power: MRPT's powFactor, the exponent on the observation likelihood.
  void update_weights(double power);

  const ObservationModel& model_;
  std::vector<RangeReading> pending_;
  bool run_filter_ = false;
  bool want_mean_likelihood_ = false;
  double gamma_ = 0.99;
  UpdateReport report_;
  // Scratch kept between updates so the hot loop does not allocate: expected[k * n + i].
  std::vector<float> expected_;
  // Per particle and reading: where the sensor stands, for the table look-ups.
  std::vector<mrpt::math::TPoint2D> sensor_at_;
  std::vector<double> prior_;
  std::vector<char> off_map_;  // per particle: some mount stands outside free space
  std::vector<SonarModel::Reading> prepared_;
  struct UsedReading {
    const SonarModel* model;
    std::size_t reading;  // index into the update's readings
  };
  std::vector<UsedReading> used_;
  // Per particle and used reading, [k * used + j]: the Gaussian's exponent (then its value),
  // and the mixture's factor and remainder.
  std::vector<float> exponent_;
  std::vector<double> hit_, rest_;
  std::vector<std::size_t> sorted_;
  decltype(m_particles) resampled_;
};

}  // namespace hycar::localizer
