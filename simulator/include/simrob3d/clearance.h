#pragma once

#include <mrpt/math/TPose2D.h>

#include "simrob3d/world.h"

namespace simrob3d {

// Ground truth for the run's records: the distance from a robot's footprint (a length x width
// rectangle centred on its pose) to the nearest wall edge or present obstacle outline, m; 0 when
// they touch. Exact for polygons (the nearest pair always involves a vertex of one of them); a
// circular obstacle is measured from its centre less its radius. Costs a pass over every wall
// edge: about 400 on the Trinity arena, a few microseconds.
double footprint_clearance(const World& world, const mrpt::math::TPose2D& pose, double length,
                           double width);

}  // namespace simrob3d
