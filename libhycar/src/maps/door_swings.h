#pragma once

// Door swings the map reader found, and what it makes of them: a swing's arc and leaf are no
// walls, and the chord from hinge to closed end is the doorway. Private to the reader.

#include <mrpt/math/TPoint2D.h>

#include <cstddef>
#include <vector>

#include "hycar/maps/dxf_drawing.h"

namespace hycar::maps {

// A door's swing as drawn: its hinge, both ends of its arc, its radius, in metres.
struct DoorSwing {
  mrpt::math::TPoint2D hinge, end0, end1;
  double radius;
};

// An arc of door radius on a wall layer that is not a quarter circle (a door drawn ajar), with
// the index of the wall path drawn for it until its leaf is found.
struct AjarSwing {
  DoorSwing arc;
  std::size_t wall;
};

// A swing arc runs from the open leaf to the closed position on the far jamb. The leaf is the
// wall-layer line from the hinge to one arc end: that line is removed (an open door is not a
// wall) and the opening is the chord from the hinge to the other end.
void resolve_swings(const std::vector<DoorSwing>& swings, DxfDrawing& d, double tol);

// A door drawn ajar: an arc of door radius that is not a quarter circle, with its leaf drawn
// from the hinge to one end. The arc and the leaf are no walls; the doorway runs from the hinge
// to the arc's other end, the door's closed position.
void resolve_ajar_swings(const std::vector<AjarSwing>& ajar, DxfDrawing& d, double tol);

}  // namespace hycar::maps
