#pragma once

#include <mrpt/math/TPolygon2D.h>

#include <vector>

#include "hycar/maps/door.h"
#include "hycar/maps/polygon_with_holes.h"

namespace hycar::maps {

struct Path;

// The room outlines of a drawing (closed paths of at least three points on region layers) that
// delimit something the walls do not. An outline is a cut between regions of the topology;
// but plans often outline every room along the faces of its walls, a wall's width or less from
// the free space's boundary the walls give (single-line walls are given [dxf] wall_thickness,
// not the thickness drawn), and each such outline would cut a strip off its room at every wall.
// An outline every point of which lies within `reach` of the free space's boundary or of a door
// repeats what the walls and doors already say, and is left out; one that crosses open floor
// (a reading corner in a hall, an alcove behind an opening wider than a door) is kept. Points
// are tested every reach / 2 along each edge.
std::vector<mrpt::math::TPolygon2D> cutting_outlines(const std::vector<Path>& outlines,
                                                     const std::vector<PolygonWithHoles>& free,
                                                     const std::vector<Door>& doors, double reach);

}  // namespace hycar::maps
