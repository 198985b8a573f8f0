#pragma once

#include <vector>

#include "hycar/maps/map_label.h"

namespace hycar::maps {

struct Path;

// Which of the wall lines are the outlines of wall bodies: piers, pillars and stretches of
// thick wall drawn each as one closed polyline (the Hôtel-Dieu's 442 piers, 0.6 to 1.2 m thick,
// with its doorways and windows the gaps between them). Such an outline is solid inside, not a
// room: it is closed, no wider than `max_thickness` (twice its area over its perimeter), and
// spans less than half the drawing, holds no label and no vertex of an open wall line, and has
// no other wall line beside it within `max_wall_thickness` along half its perimeter or more (the
// inner face of a room's walls drawn as nested outlines). A room drawn as one closed outline
// holds its label, or is wider, or has its walls' other faces beside it.
std::vector<bool> wall_bodies(const std::vector<Path>& walls, const std::vector<MapLabel>& labels,
                              double max_thickness, double max_wall_thickness);

}  // namespace hycar::maps
