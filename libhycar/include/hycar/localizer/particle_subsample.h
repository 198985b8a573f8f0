#pragma once

#include <mrpt/math/TPoint2D.h>

#include <cstddef>
#include <vector>

namespace hycar::localizer {

class SonarMcl;

// How many particles a picture of the cloud shows: enough for its shape, without a thousand dots.
inline constexpr std::size_t kDrawnParticles = 250;

// The positions of every n-th particle, n = count / `about` (every particle when there are
// fewer than twice `about`), in the filter's order: the same filter gives the same subsample.
// Costs one pose read per particle shown.
std::vector<mrpt::math::TPoint2D> particle_subsample(const SonarMcl& pdf, std::size_t about);

}  // namespace hycar::localizer
