#pragma once

#include <mrpt/math/TPoint2D.h>

#include <vector>

#include "simrob3d/cycle_observer.h"

namespace hycar::experiment {

// A video frame's layer of particles (a subsample, localizer::particle_subsample): small pink
// squares, drawn under every line so that the estimate and the plans stay visible over the cloud.
simrob3d::FigureLayer particle_layer(std::vector<mrpt::math::TPoint2D> particles);

}  // namespace hycar::experiment
