#pragma once

#include <vector>

#include "hycar/maps/map_label.h"

namespace hycar::maps {

struct Path;

// Which of the wall lines are the outlines of wall bodies: piers, pillars and stretches of
// thick wall drawn each as one closed polyline (the Hôtel-Dieu's 442 piers, 0.6 to 1.2 m thick,
// with its doorways and windows the gaps between them). Such an outline is solid inside, not a
// room: it is closed, no wider than `max_thickness` (twice its area over its perimeter), and
// holds no label and no vertex of another wall line, and is not the inner ring of a wall drawn
// as two nested outlines (an outline around it no more than `max_wall_thickness` wider). A room
// drawn as one closed outline holds its label, or is wider, or is such an inner ring.
std::vector<bool> wall_bodies(const std::vector<Path>& walls, const std::vector<MapLabel>& labels,
                              double max_thickness, double max_wall_thickness);

}  // namespace hycar::maps
