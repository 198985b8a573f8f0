#pragma once

#include <mrpt/math/TSegment2D.h>

#include <array>
#include <optional>
#include <vector>

#include "hycar/maps/door.h"

namespace hycar::maps {

struct DxfOptions;
struct Path;

// An opening of door width between the ends of two walls, or one wider (Door::wide: a garage
// or patio door, a wide passage). The line across it shuts it for the computation of the
// building's interior (so that an open entrance does not let the outside in, and a garage is a
// room of the building); the door is the portal across it. The caps shut the ends of
// double-line walls whose faces stop without a jamb, so that the body between the faces is
// wall, not a channel from one doorway to the next; they are needed whether or not the opening
// is shut.
struct WallGap {
  mrpt::math::TSegment2D across;
  std::vector<mrpt::math::TSegment2D> caps;
  // The jamb (drawn, or a cap) at the middle of which each end of `across` lies, for the ends of
  // double-line walls: in exact arithmetic a middle of a slanted jamb is off it by rounding.
  std::array<std::optional<mrpt::math::TSegment2D>, 2> jambs;
  Door door;
  // The door line or swing of the drawing that already spans it, if one does.
  std::optional<mrpt::math::TSegment2D> drawn_door;
};

// The gaps between facing ends of walls, found in lines already snapped: ends of centre-lines
// (single-line walls), and ends of double-line walls, where a jamb line joins the two faces or
// the faces stop side by side. Two ends make a gap when they point at each other within 10
// degrees, nothing of the walls lies between them, each is the other's nearest such end, and
// the clear width lies within [dxf] door_min_width..door_max_width. Ends left without a partner
// are then paired the same way across door_max_width..max_opening_width, as wide openings;
// pairing them in a second round keeps every doorway what it is without them. A wall end facing the
// middle of another wall makes no gap, nor does a window drawn in the opening.
// `piers` tells which faces outline a pier (see wall_bodies): its ends may be as wide as
// [dxf] max_pier_thickness.
// What find_wall_gaps finds: the gaps, and the caps of the open ends (faces that stop side by
// side) no gap takes: a partition that stops in open floor has its body closed there, or the
// body between its faces would be a channel of the room around it, and the wall would not be.
struct WallOpenings {
  std::vector<WallGap> gaps;
  std::vector<mrpt::math::TSegment2D> loose_caps;
};

WallOpenings find_wall_gaps(const std::vector<Path>& faces, const std::vector<Path>& centre_lines,
                            const std::vector<Door>& doors, const DxfOptions& options,
                            const std::vector<bool>& piers = {});

}  // namespace hycar::maps
