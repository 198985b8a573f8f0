#include "hycar/localizer/pose_increment_sampler.h"

#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/random/RandomGenerators.h>
#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <vector>

using hycar::localizer::PoseIncrementSampler;

namespace {

mrpt::poses::CPosePDFGaussian correlated_change() {
  mrpt::poses::CPosePDFGaussian g;
  g.mean = mrpt::poses::CPose2D(0.05, 0.01, 0.3);
  g.cov.setZero();
  g.cov(0, 0) = 1e-4;
  g.cov(1, 1) = 4e-4;
  g.cov(2, 2) = 1e-3;
  g.cov(0, 1) = g.cov(1, 0) = 5e-5;
  g.cov(0, 2) = g.cov(2, 0) = -2e-5;
  return g;
}

struct Moments {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

Moments sample_moments(const mrpt::poses::CPosePDFGaussian& g, int n, unsigned seed) {
  PoseIncrementSampler sampler(g);
  mrpt::random::CRandomGenerator generator(seed);
  std::vector<Eigen::Vector3d> draws;
  Moments m;
  for (int i = 0; i < n; ++i) {
    const PoseIncrementSampler::Increment d = sampler.draw(generator);
    draws.emplace_back(d.x, d.y, d.phi);
    m.mean += draws.back() / n;
  }
  for (const Eigen::Vector3d& d : draws)
    m.cov += (d - m.mean) * (d - m.mean).transpose() / n;
  return m;
}

}  // namespace

TEST_CASE("pose increments: the draws have the motion model's mean and full covariance",
          "[localizer]") {
  const mrpt::poses::CPosePDFGaussian g = correlated_change();
  const Moments m = sample_moments(g, 200000, 7);
  const Eigen::Vector3d want_mean(g.mean.x(), g.mean.y(), g.mean.phi());
  for (int a = 0; a < 3; ++a) {
    INFO("component " << a);
    // Five standard errors of the mean.
    CHECK(std::abs(m.mean(a) - want_mean(a)) < 5 * std::sqrt(g.cov(a, a) / 200000));
    for (int b = 0; b < 3; ++b) {
      INFO("covariance entry " << a << ", " << b);
      // The standard error of a sample covariance is about sqrt((s_aa s_bb + s_ab^2) / n).
      const double se = std::sqrt((g.cov(a, a) * g.cov(b, b) + g.cov(a, b) * g.cov(a, b)) / 200000);
      CHECK(std::abs(m.cov(a, b) - g.cov(a, b)) < 5 * se);
    }
  }
}

TEST_CASE("pose increments: a component without noise is drawn without spread", "[localizer]") {
  mrpt::poses::CPosePDFGaussian g = correlated_change();
  g.cov(2, 2) = 0;
  g.cov(0, 2) = g.cov(2, 0) = 0;
  const Moments m = sample_moments(g, 20000, 3);
  CHECK(m.cov(2, 2) < 1e-20);
  CHECK(std::abs(m.mean(2) - 0.3) < 1e-12);
  CHECK(std::abs(m.cov(1, 1) - 4e-4) < 4e-5);
}

TEST_CASE("pose increments: the generator's seed fixes every draw", "[localizer]") {
  const PoseIncrementSampler sampler(correlated_change());
  const auto draws = [&](unsigned seed) {
    PoseIncrementSampler s = sampler;
    mrpt::random::CRandomGenerator generator(seed);
    std::vector<double> out;
    for (int i = 0; i < 100; ++i) {
      const PoseIncrementSampler::Increment d = s.draw(generator);
      out.insert(out.end(), {d.x, d.y, d.phi});
    }
    return out;
  };
  CHECK(draws(5) == draws(5));
  CHECK(draws(5) != draws(6));
}
