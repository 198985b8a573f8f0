#include "hycar/localizer/pose_estimate.h"

#include <catch2/catch.hpp>

#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

using hycar::localizer::estimate_pose;
using hycar::localizer::EstimateOptions;
using hycar::localizer::PoseEstimate;
using hycar::localizer::WeightedPose;
using mrpt::math::TPose2D;

namespace {

// `count` particles around `centre`, a tight cloud as a converged filter leaves it.
void add_cluster(std::vector<WeightedPose>& cloud, const TPose2D& centre, int count, double weight,
                 unsigned seed, double sigma_xy = 0.01, double sigma_theta = 0.03) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> xy(0.0, sigma_xy), th(0.0, sigma_theta);
  for (int i = 0; i < count; ++i) {
    cloud.push_back(
        {{centre.x + xy(rng), centre.y + xy(rng), mrpt::math::wrapToPi(centre.phi + th(rng))},
         weight});
  }
}

double heading_gap(double a, double b) {
  return std::abs(mrpt::math::wrapToPi(a - b));
}

}  // namespace

TEST_CASE("pose estimate: a bimodal cloud gives the heavier mode, not a point between",
          "[localizer]") {
  const EstimateOptions opts;
  const TPose2D heavy{1.0, 0.5, 0.3}, light{1.6, 0.9, -2.0};
  // Modes far apart (as symmetric places are) and modes just beyond two cluster radii, where a
  // seed cell between them could pull the estimate towards both.
  for (const double gap_scale : {1.0, 0.35}) {
    const TPose2D other{heavy.x + gap_scale * (light.x - heavy.x),
                        heavy.y + gap_scale * (light.y - heavy.y), light.phi};
    INFO("light mode at " << other.x << " " << other.y);
    {
      INFO("weight 70/30 with equal counts");
      std::vector<WeightedPose> cloud;
      add_cluster(cloud, heavy, 200, 0.7, 1);
      add_cluster(cloud, other, 200, 0.3, 2);
      const PoseEstimate e = estimate_pose(cloud, opts);
      CHECK(std::hypot(e.pose.x - heavy.x, e.pose.y - heavy.y) < 0.005);
      CHECK(heading_gap(e.pose.phi, heavy.phi) < 0.01);
      CHECK(e.cluster_weight == Approx(0.7).margin(0.01));
    }
    {
      INFO("the heavier mode has fewer particles: weight decides, not count");
      std::vector<WeightedPose> cloud;
      add_cluster(cloud, heavy, 120, 0.7 / 120, 3);
      add_cluster(cloud, other, 280, 0.3 / 280, 4);
      const PoseEstimate e = estimate_pose(cloud, opts);
      CHECK(std::hypot(e.pose.x - heavy.x, e.pose.y - heavy.y) < 0.005);
      CHECK(heading_gap(e.pose.phi, heavy.phi) < 0.01);
      CHECK(e.cluster_weight == Approx(0.7).margin(0.01));
      // Only the heavy mode's 120 of 400 particles are near the estimate.
      CHECK(e.grouped == Approx(120.0 / 400).margin(0.03));
    }
  }
}

TEST_CASE("pose estimate: the heading mean wraps across +-pi", "[localizer]") {
  const EstimateOptions opts;
  SECTION("symmetric about pi") {
    const std::vector<WeightedPose> cloud{{{1.0, 1.0, std::numbers::pi - 0.1}, 1.0},
                                          {{1.0, 1.0, -std::numbers::pi + 0.1}, 1.0}};
    const PoseEstimate e = estimate_pose(cloud, opts);
    // An arithmetic mean would say 0, pointing the opposite way.
    CHECK(heading_gap(e.pose.phi, std::numbers::pi) < 1e-9);
    CHECK(e.dispersion_theta == Approx(0.1).epsilon(1e-9));
    CHECK(e.certainty == Approx(1.0));
  }
  SECTION("weighted 3:1 across the cut") {
    const std::vector<WeightedPose> cloud{{{1.0, 1.0, std::numbers::pi - 0.1}, 3.0},
                                          {{1.0, 1.0, -std::numbers::pi + 0.1}, 1.0}};
    const PoseEstimate e = estimate_pose(cloud, opts);
    // Angle of 3 u(pi - 0.1) + u(-pi + 0.1).
    const double expected = std::atan2(2 * std::sin(0.1), -4 * std::cos(0.1));
    CHECK(heading_gap(e.pose.phi, expected) < 1e-9);
    CHECK(heading_gap(e.pose.phi, std::numbers::pi) < 0.1);
  }
}

TEST_CASE("pose estimate: certainty, grouped, dispersion and covariance by hand", "[localizer]") {
  // A cluster centred at (1.05, 1.05) heading 0 (symmetric, so its weighted mean is exactly
  // there), inside one cluster cell, and two far particles.
  const std::vector<WeightedPose> cloud{
      {{1.05, 1.05, 0.0}, 2.0},   // at the estimate
      {{1.09, 1.05, 0.0}, 1.0},   // 4 cm: certain, grouped
      {{1.01, 1.05, 0.0}, 1.0},   // 4 cm: certain, grouped
      {{1.05, 1.11, 0.4}, 1.0},   // 6 cm: neither
      {{1.05, 0.99, -0.4}, 1.0},  // 6 cm: neither
      {{1.05, 1.08, 0.3}, 0.5},   // 3 cm, but heading beyond certainty_heading: grouped only
      {{1.05, 1.02, -0.3}, 0.5},  // likewise
      {{2.05, 1.05, 0.0}, 1.0},   // 1 m away
      {{1.05, 2.05, std::numbers::pi}, 1.0},  // 1 m away, opposite heading
  };
  const EstimateOptions opts{.cluster_radius = 0.10,
                             .certainty_radius = 0.05,
                             .certainty_heading = 0.26,
                             .grouped_radius = 0.05};
  const PoseEstimate e = estimate_pose(cloud, opts);
  const double total = 9.0;
  CHECK(e.pose.x == Approx(1.05).margin(1e-12));
  CHECK(e.pose.y == Approx(1.05).margin(1e-12));
  CHECK(e.pose.phi == Approx(0.0).margin(1e-12));
  CHECK(e.cluster_weight == Approx(7.0 / total));
  CHECK(e.certainty == Approx(4.0 / total));
  CHECK(e.grouped == Approx(5.0 / 9.0));
  const double d2 = 2 * 0.04 * 0.04 + 2 * 0.06 * 0.06 + 2 * 0.5 * 0.03 * 0.03 + 2 * 1.0;
  CHECK(e.dispersion_xy == Approx(std::sqrt(d2 / total)).epsilon(1e-9));
  const double t2 = 2 * 0.4 * 0.4 + 2 * 0.5 * 0.3 * 0.3 + std::numbers::pi * std::numbers::pi;
  CHECK(e.dispersion_theta == Approx(std::sqrt(t2 / total)).epsilon(1e-9));
  // Covariance of the 7-weight cluster only.
  CHECK(e.cov(0, 0) == Approx(2 * 0.04 * 0.04 / 7).epsilon(1e-9));
  CHECK(e.cov(1, 1) == Approx((2 * 0.06 * 0.06 + 2 * 0.5 * 0.03 * 0.03) / 7).epsilon(1e-9));
  CHECK(e.cov(2, 2) == Approx((2 * 0.4 * 0.4 + 2 * 0.5 * 0.3 * 0.3) / 7).epsilon(1e-9));
  CHECK(e.cov(1, 2) == Approx((2 * 0.06 * 0.4 + 2 * 0.5 * 0.03 * 0.3) / 7).epsilon(1e-9));
  CHECK(e.cov(2, 1) == Approx(e.cov(1, 2)));
  CHECK(e.cov(0, 1) == Approx(0.0).margin(1e-12));
  CHECK(e.cov(0, 2) == Approx(0.0).margin(1e-12));

  SECTION("scaling every weight changes nothing") {
    std::vector<WeightedPose> scaled = cloud;
    for (auto& p : scaled)
      p.weight *= 1e-30;
    const PoseEstimate s = estimate_pose(scaled, opts);
    CHECK(s.pose.x == Approx(e.pose.x).margin(1e-12));
    CHECK(s.pose.y == Approx(e.pose.y).margin(1e-12));
    CHECK(s.certainty == Approx(e.certainty));
    CHECK(s.dispersion_xy == Approx(e.dispersion_xy));
  }
}

TEST_CASE("pose estimate: no particles or no weight is rejected", "[localizer]") {
  const EstimateOptions opts;
  CHECK_THROWS_AS(estimate_pose({}, opts), std::invalid_argument);
  const std::vector<WeightedPose> zero{{{1.0, 1.0, 0.0}, 0.0}, {{2.0, 1.0, 0.0}, 0.0}};
  CHECK_THROWS_AS(estimate_pose(zero, opts), std::invalid_argument);
}

TEST_CASE("pose estimate: the particles' order does not matter", "[localizer]") {
  std::vector<WeightedPose> cloud;
  add_cluster(cloud, {1.0, 0.5, 3.0}, 300, 0.6 / 300, 5, 0.02, 0.1);  // straddles +-pi
  add_cluster(cloud, {0.4, 0.8, -1.0}, 300, 0.3 / 300, 6, 0.03, 0.1);
  add_cluster(cloud, {1.3, 0.2, 1.0}, 100, 0.1 / 100, 7, 0.2, 2.0);
  const EstimateOptions opts;
  const PoseEstimate ref = estimate_pose(cloud, opts);
  std::mt19937 rng(8);
  for (int round = 0; round < 5; ++round) {
    std::shuffle(cloud.begin(), cloud.end(), rng);
    const PoseEstimate e = estimate_pose(cloud, opts);
    // Only the summation order changes, so only rounding may differ.
    CHECK(e.pose.x == Approx(ref.pose.x).margin(1e-12));
    CHECK(e.pose.y == Approx(ref.pose.y).margin(1e-12));
    CHECK(heading_gap(e.pose.phi, ref.pose.phi) < 1e-12);
    CHECK(e.cluster_weight == Approx(ref.cluster_weight).margin(1e-12));
    CHECK(e.certainty == Approx(ref.certainty).margin(1e-12));
    CHECK(e.grouped == ref.grouped);
    CHECK(e.dispersion_xy == Approx(ref.dispersion_xy).margin(1e-12));
    CHECK(e.dispersion_theta == Approx(ref.dispersion_theta).margin(1e-12));
  }
  // And the estimate is the heavy mode's, across the cut.
  CHECK(std::hypot(ref.pose.x - 1.0, ref.pose.y - 0.5) < 0.01);
  CHECK(heading_gap(ref.pose.phi, 3.0) < 0.03);
}
