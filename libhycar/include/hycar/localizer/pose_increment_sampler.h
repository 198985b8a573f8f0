#pragma once

#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/random/RandomGenerators.h>

#include <Eigen/Core>
#include <boost/random/normal_distribution.hpp>

#include <cstdint>
#include <limits>

namespace hycar::localizer {

// Draws 2-D pose increments from a Gaussian pose change (x, y, phi with full covariance), for the
// motion step, which needs three normal variates per particle and update. MRPT's sampler takes
// them from the polar method (a logarithm and a square root each), a tenth of a whole update;
// Boost's normal distribution uses the ziggurat, mostly one table compare per variate. The
// variates are driven by an MRPT generator, so that seeding it fixes every draw.
class PoseIncrementSampler {
 public:
  // Reads the mean and factors the covariance, once per action. A semidefinite covariance
  // (a pose component without noise) is fine: its direction just draws no spread.
  explicit PoseIncrementSampler(const mrpt::poses::CPosePDFGaussian& change);

  struct Increment {
    double x, y, phi;
  };
  Increment draw(mrpt::random::CRandomGenerator& generator) {
    Bits bits{generator};
    const Eigen::Vector3d n{normal_(bits), normal_(bits), normal_(bits)};
    const Eigen::Vector3d d = mean_ + factor_ * n;
    return {d.x(), d.y(), d.z()};
  }

 private:
  // MRPT's generator as the uniform bit source Boost's distributions take.
  struct Bits {
    using result_type = std::uint32_t;
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
    result_type operator()() { return generator.drawUniform32bit(); }
    mrpt::random::CRandomGenerator& generator;
  };

  Eigen::Vector3d mean_;
  Eigen::Matrix3d factor_;  // factor * factor^T = covariance
  boost::random::normal_distribution<double> normal_;
};

}  // namespace hycar::localizer
