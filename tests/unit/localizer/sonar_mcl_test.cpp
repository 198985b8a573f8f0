#include "hycar/localizer/sonar_mcl.h"

#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/random/RandomGenerators.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "hycar/localizer/observation_model.h"
#include "hycar/localizer/pose_increment_sampler.h"
#include "hycar/localizer/sonar_model_options.h"

using hycar::localizer::ObservationModel;
using hycar::localizer::PoseIncrementSampler;
using hycar::localizer::RangeOracle;
using hycar::localizer::SonarMcl;

namespace {

// The motion step never asks the map anything.
class OpenSpace : public RangeOracle {
 public:
  double expected(double, double, double) const override { return 1.0; }
  std::size_t bytes() const override { return 0; }
};

}  // namespace

TEST_CASE(
    "fixed sample size: every particle moves by its own draw of the motion model, as MRPT's 3-D "
    "composition would move it",
    "[localizer]") {
  const ObservationModel model({{0, 0, 0, 0, 0.5, 0.01, 1.0}}, {},
                               [](double, double, double) -> std::shared_ptr<const RangeOracle> {
                                 return std::make_shared<OpenSpace>();
                               });
  SonarMcl mcl(model);
  // Headings all round, some next to +-pi, where the sum with the increment must wrap.
  std::size_t made = 0;
  mcl.reset(200, [&] {
    const std::size_t k = made++;
    return mrpt::math::TPose2D{0.01 * static_cast<double>(k % 17),
                               -0.02 * static_cast<double>(k % 5),
                               mrpt::math::wrapToPi(-3.14 + 0.0315 * static_cast<double>(k))};
  });
  const auto before = mcl.cloud();

  mrpt::obs::CActionRobotMovement2D::TMotionModelOptions mm;
  mm.modelSelection = mrpt::obs::CActionRobotMovement2D::mmGaussian;
  mrpt::obs::CActionRobotMovement2D motion;
  motion.computeFromOdometry(mrpt::poses::CPose2D(0.05, 0.01, 0.3), mm);
  mrpt::obs::CActionCollection actions;
  actions.insert(motion);

  mrpt::bayes::CParticleFilter::TParticleFilterOptions options;
  options.adaptiveSampleSize = false;
  mcl.set_readings({}, false, 0.99);
  mrpt::random::getRandomGenerator().randomize(42);
  mcl.prediction_and_update_pfStandardProposal(&actions, nullptr, options);

  auto& generator = mrpt::random::getRandomGenerator();
  generator.randomize(42);
  const auto* change = dynamic_cast<const mrpt::poses::CPosePDFGaussian*>(
      actions.getBestMovementEstimation()->poseChange.get());
  REQUIRE(change != nullptr);
  PoseIncrementSampler sampler(*change);
  int off = 0;
  double largest_step = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    const PoseIncrementSampler::Increment d = sampler.draw(generator);
    const mrpt::poses::CPose2D increment(d.x, d.y, d.phi);
    const mrpt::math::TPose3D want =
        (mrpt::poses::CPose3D(mrpt::poses::CPose2D(before[i].d)) + mrpt::poses::CPose3D(increment))
            .asTPose();
    const auto& got = mcl.cloud()[i].d;
    const bool same = std::abs(got.x - want.x) < 1e-12 && std::abs(got.y - want.y) < 1e-12 &&
                      std::abs(mrpt::math::wrapToPi(got.phi - want.yaw)) < 1e-12 &&
                      std::abs(got.phi) <= std::numbers::pi;
    off += same ? 0 : 1;
    largest_step = std::max(largest_step, std::hypot(got.x - before[i].d.x, got.y - before[i].d.y));
  }
  CHECK(off == 0);
  // The draws moved the particles: the comparison above is not of unmoved poses.
  CHECK(largest_step > 0.03);
}
