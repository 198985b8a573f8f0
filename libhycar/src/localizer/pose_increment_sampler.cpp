#include "hycar/localizer/pose_increment_sampler.h"

#include <Eigen/Eigenvalues>

namespace hycar::localizer {

PoseIncrementSampler::PoseIncrementSampler(const mrpt::poses::CPosePDFGaussian& change)
    : mean_(change.mean.x(), change.mean.y(), change.mean.phi()) {
  // The eigen-decomposition rather than a Cholesky factor: it also takes the singular
  // covariances a motion model gives for a component it does not perturb.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(change.cov.asEigen());
  factor_ = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

}  // namespace hycar::localizer
