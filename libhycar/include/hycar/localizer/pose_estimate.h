#pragma once

#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/math/TPose2D.h>

#include <vector>

namespace hycar::localizer {

// A weighted particle as the estimator reads it.
struct WeightedPose {
  mrpt::math::TPose2D pose;
  double weight = 0;  // >= 0, need not be normalised
};

// Summary of a particle cloud around its dominant cluster.
struct PoseEstimate {
  mrpt::math::TPose2D pose;         // weighted mean of the dominant cluster
  mrpt::math::CMatrixDouble33 cov;  // of the cluster, x y theta
  double cluster_weight = 0;        // share of the weight in the cluster
  double certainty = 0;             // share of the weight near the estimate
  double dispersion_xy = 0;         // weighted RMS distance of all particles to the estimate, m
  double dispersion_theta = 0;      // weighted RMS heading difference to it, rad
  double grouped = 0;               // share of particles (by count) near the estimate
};

struct EstimateOptions {
  double cluster_radius = 0.10;
  double certainty_radius = 0.05;
  double certainty_heading = 0.26;  // rad
  double grouped_radius = 0.05;
};

// The densest spot is found on a grid of cluster_radius cells (weight of each 3 x 3 block of
// cells); the estimate is the weighted mean, circular in heading, of the particles within
// cluster_radius of it, refined twice. A multimodal cloud gives the heaviest mode, never a point
// between modes. Throws std::invalid_argument for an empty cloud or one without weight.
PoseEstimate estimate_pose(const std::vector<WeightedPose>& particles,
                           const EstimateOptions& options);

}  // namespace hycar::localizer
