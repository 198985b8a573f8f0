#pragma once

#include <cstddef>
#include <vector>

namespace hycar::maps {

struct DxfOptions;
struct Path;

// Single-line plans often stop a wall's line where its body meets the other wall's face, not
// on the other wall's line: the west wall's line ends at the inner face of the south wall,
// half that wall's thickness short of the south wall's line, and the room is not closed. Each
// open end of a centre-line (lines[first_centre..]) that meets no wall line within snapping
// distance is lengthened straight on to the first wall line it would cross at more than 10
// degrees, if that lies closer than both [dxf] max_wall_thickness and door_min_width, and on
// by half [dxf] snap_tolerance past it so that the two cross. A wall line in line with the end
// (the far side of a doorway) is never joined, and no gap narrower than door_min_width is a
// doorway, so no doorway is closed; a T missed by more than that stays open. The lines are
// bucketed once (SegmentGrid); each end then tests the lines near its reach.
void join_centre_line_ends(std::vector<Path>& lines, std::size_t first_centre,
                           const DxfOptions& options);

}  // namespace hycar::maps
