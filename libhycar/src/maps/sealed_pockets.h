#pragma once

// After an open side is closed: the free space it walls in that was outside. Private to the
// polygon map's construction.

#include <mrpt/math/TSegment2D.h>

#include <vector>

#include "hycar/maps/polygon_with_holes.h"

namespace hycar::maps {

// Free space that a closed open side walls in, with no way into the building's main floor
// (polygons[0]): it lay outside before the side was closed, a planter or a recess of the
// facade open only to the outside (oliland's 6.6 m2 strip between its south facade and a low
// wall). A room sealed by walls alone stays: it touches no closing.
void drop_sealed_pockets(std::vector<PolygonWithHoles>& polygons,
                         const std::vector<mrpt::math::TSegment2D>& closings);

}  // namespace hycar::maps
