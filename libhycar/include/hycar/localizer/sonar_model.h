#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "hycar/localizer/normal_cdf.h"
#include "hycar/localizer/sonar_model_options.h"

namespace hycar::localizer {

// Thrun's beam model (Probabilistic Robotics, §6.3) for one range sensor with limits
// [min_range, max_range]: a mixture of a Gaussian hit around the expected range, an exponential
// for unexpected short readings, a point mass at max range and a uniform floor.
//
// The result is a mixed density: the hit, short and random parts are densities in 1/m over
// [min_range, max_range], the max part is a probability carried by the readings within
// `max_range_tolerance` of max_range. Integrating the continuous parts over the interval and
// adding z_max / (sum of weights) gives 1.
//
// A reading or expected range outside [min_range, max_range] is taken as the nearest limit: the
// sensor cannot report, nor expect to see, anything beyond them.
class SonarModel {
 public:
  // Validates the options (InputError) and the range limits (std::invalid_argument).
  SonarModel(const SonarModelOptions& options, double min_range, double max_range);

  // What a reading contributes independently of the expected range, computed once per reading
  // so that the particle loop evaluates a single exponential per particle.
  struct Reading {
    double range;       // clamped to [min_range, max_range]
    double short_term;  // z_short * lambda * exp(-lambda * range)
    double max_term;    // z_max when a max reading, else 0
  };
  Reading prepare(double reading) const;

  // p(reading | expected): the z-weighted sum of the four parts divided by the weights' sum.
  double likelihood(double reading, double expected) const;
  double likelihood(const Reading& reading, double expected) const {
    const Terms t = terms(reading, expected);
    return t.hit * std::exp(t.exponent) + t.rest;
  }
  // The likelihood split as hit * exp(exponent) + rest, so that a loop over many readings can
  // take all the exponentials in one vectorised pass. The exponential in single precision:
  // its 1e-7 relative error is far below what the mixture's parameters are known to.
  struct Terms {
    float exponent;  // -z^2 / 2 of the Gaussian hit
    double hit;      // the hit part's factor, normalised
    double rest;     // short, max and random parts, normalised
  };
  Terms terms(const Reading& reading, double expected) const {
    const double e = clamp(expected);
    const Norms n = norms(e);
    const double z = (reading.range - e) / options_.sigma(e);
    // Whether the short part applies depends on the particle: a select, not a branch the
    // predictor would miss on about every other particle.
    const double short_part =
        reading.range <= e && e > min_range_ ? reading.short_term * n.short_ : 0.0;
    return {static_cast<float>(-0.5 * z * z), options_.z_hit * n.hit * inv_weight_sum_,
            (reading.max_term + z_rand_term_ + short_part) * inv_weight_sum_};
  }
  // log of the above; -infinity when the likelihood is 0 (possible only with z_rand = 0).
  double log_likelihood(double reading, double expected) const;

  // Fox's P(d < o | l) for the distance filter: the mass of the expected-measurement
  // distribution N(expected, sigma(expected)) beyond `reading`, 1 - Phi((reading - expected) /
  // sigma). Near 1 when the reading is much shorter than expected.
  double prob_shorter(double reading, double expected) const {
    return prob_shorter(reading, expected, NormalCdf::table());
  }
  // The same with the table passed in, for loops that look it up once.
  double prob_shorter(double reading, double expected, const NormalCdf& cdf) const {
    const double e = clamp(expected);
    // 1 - Phi(x) written as Phi(-x): no cancellation when the reading is far shorter.
    return cdf((e - reading) / options_.sigma(e));
  }

  // True for readings the model scores with the max-range point mass.
  bool is_max_reading(double reading) const {
    return reading >= max_range_ - options_.max_range_tolerance;
  }

  double p_hit(double reading, double expected) const;
  double p_short(double reading, double expected) const;
  double p_rand() const { return 1.0 / (max_range_ - min_range_); }

  const SonarModelOptions& options() const { return options_; }
  double min_range() const { return min_range_; }
  double max_range() const { return max_range_; }

 private:
  double clamp(double range) const { return std::clamp(range, min_range_, max_range_); }
  // Normalisers that depend only on the expected range, tabulated over [min_range, max_range]
  // and interpolated linearly (relative error below 1e-6 at the default 4096 steps).
  struct Norms {
    double hit;     // 1 / (sigma * sqrt(2 pi) * truncated mass)
    double short_;  // 1 / (exp(-lambda min) - exp(-lambda expected)), 0 where empty
  };
  Norms norms(double e) const {
    const double u = (e - min_range_) * inv_norm_step_;
    const int i = std::clamp(static_cast<int>(u), 0, kNormSteps - 1);
    const double t = u - i;
    const Norms& a = norm_table_[i];
    const Norms& b = norm_table_[i + 1];
    return {a.hit + t * (b.hit - a.hit), a.short_ + t * (b.short_ - a.short_)};
  }
  Norms exact_norms(double expected) const;
  std::vector<Norms> norm_table_;
  static constexpr int kNormSteps = 4096;
  double norm_step_ = 0;
  double inv_norm_step_ = 0;
  double inv_weight_sum_ = 0;
  double z_rand_term_ = 0;

  SonarModelOptions options_;
  double min_range_;
  double max_range_;
  double weight_sum_;
};

}  // namespace hycar::localizer
