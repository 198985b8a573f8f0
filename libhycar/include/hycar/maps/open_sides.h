#pragma once

#include <mrpt/math/TSegment2D.h>

#include <vector>

namespace hycar::maps {

// The sides a building's walls leave open: a plan of half a building, whose walls stop where
// the sheet does, or a survey's outline with a side missing. Without them closed, the outside
// runs in through the open side and the rooms behind it are taken for the outside.
//
// The walls are sampled every `spacing` and triangulated (Delaunay). The outside is what a disc
// `widest` across reaches from beyond the walls: a flood over the triangles whose circumcircle
// is wider than the disc, across edges longer than it. It stops at every opening of `widest` or
// less, and short of concave corners. Past those, the rest of the triangles fall into stretches
// bounded by edges of at most 2 * spacing (along and between walls). A stretch of a twentieth
// or more of the walls' convex hull is part of the building (the floor behind an open side: the
// lobby of oliland's half building, 7 % of its hull); a smaller one (the corner of a facade, a
// recess, a porch: 3 % of ben-hudson's house) is outside. The edges between the outside and
// the rest that do not lie along a wall are returned, to be closed: the open sides, and the gaps
// of the facade beside them. Empty when no stretch is part of the building, or `widest` <=
// 2 * spacing. Sorted, so that the result does not depend on the triangulation's order.
std::vector<mrpt::math::TSegment2D> open_sides(const std::vector<mrpt::math::TSegment2D>& walls,
                                               double spacing, double widest);

// The area of the convex hull of the lines' ends.
double hull_area(const std::vector<mrpt::math::TSegment2D>& lines);

// The smaller side of the box that holds all but the outer 2 % (one at least) of the lines' ends
// on each side: a stray line kilometres long (a survey's axis left on the wall layer) does not
// make the building that large.
double smaller_extent(const std::vector<mrpt::math::TSegment2D>& lines);

}  // namespace hycar::maps
