#include "hycar/localizer/particle_subsample.h"

#include <algorithm>

#include "hycar/localizer/sonar_mcl.h"

namespace hycar::localizer {

std::vector<mrpt::math::TPoint2D> particle_subsample(const SonarMcl& pdf, std::size_t about) {
  const std::size_t count = pdf.particlesCount();
  const std::size_t stride = std::max<std::size_t>(1, count / std::max<std::size_t>(1, about));
  std::vector<mrpt::math::TPoint2D> points;
  points.reserve(count / stride + 1);
  for (std::size_t i = 0; i < count; i += stride) {
    const auto p = pdf.getParticlePose(i);
    points.push_back({p.x, p.y});
  }
  return points;
}

}  // namespace hycar::localizer
