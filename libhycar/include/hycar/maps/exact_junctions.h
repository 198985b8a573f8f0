#pragma once

#include <mrpt/math/TSegment2D.h>

#include <vector>

namespace hycar::maps {

// A drawing's lines meet where the end of one lies on another (a wall drawn up to a slanted
// wall, a line across a doorway from the middle of a slanted jamb), but only in floating point:
// in the exact arithmetic of the rooms' arrangement such an end is a rounding off the line, and
// the crack between them joins the rooms either side (oliland's partition up to its slanted
// front stood open so, and the wall between two offices was not one). Splits each segment at
// every end of another that lies within a rounding of its interior (1e-9 of the coordinates'
// size, 1 nm at least) without lying on it exactly (CGAL's exact predicates), so that the lines
// meet exactly there. Segments already meeting exactly are returned as they are.
std::vector<mrpt::math::TSegment2D> split_at_near_ends(
    const std::vector<mrpt::math::TSegment2D>& segments);

}  // namespace hycar::maps
