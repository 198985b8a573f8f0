#pragma once

#include <mrpt/math/TSegment2D.h>

namespace hycar::maps {

// A doorway: the segment across the opening, which becomes a portal between regions.
struct Door {
  mrpt::math::TSegment2D opening;
  bool from_swing_arc = false;  // recognised from a door-swing arc rather than a door-layer line
  bool from_wall_gap = false;   // an opening between wall ends, with nothing drawn across it
  // Of those, one wider than [dxf] door_max_width (up to max_opening_width): a garage or patio
  // door, or a wide passage between rooms.
  bool wide = false;
};

}  // namespace hycar::maps
