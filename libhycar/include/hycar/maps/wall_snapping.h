#pragma once

#include <vector>

#include "hycar/maps/door.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/polygon_with_holes.h"

namespace hycar::maps {

// The small flaws of hand-drawn plans, closed before the walls are read: ends that stop just
// short, or just beside, of what they were drawn to meet.

// Path ends within `tol` of each other are joined, an end within `tol` of another vertex moves
// onto it, and an end that meets nothing is lengthened by `tol`, so that a line stopping just
// short of a wall crosses it and closes the room; or, if lengthened it would still meet
// nothing, moves onto the nearest line within `tol` beside it.
void snap_and_extend(std::vector<Path>& paths, double tol);

// Every vertex of a closed outline within `tol` of another path's segment, but not on it, moves
// onto its nearest point there: a closed outline has no end to lengthen.
void snap_outline_vertices(std::vector<Path>& paths, double tol);

// Moves each end of a swing's door within `tol` of a corner of the free space onto that corner.
void snap_door_ends(std::vector<Door>& doors, const std::vector<PolygonWithHoles>& free,
                    double tol);

}  // namespace hycar::maps
