#pragma once

#include <string>
#include <vector>

namespace hycar::maps {

struct DxfDrawing;
struct Path;

// Walls drawn on a layer no name explains: CAD users put a late partition on "Layer 1" as often
// as on the wall layer. Of the open lines on layers of no role that lie within the walls' extent,
// a layer's are taken for walls when they read as a wall's two faces and meet the walls: at
// least half of their length runs beside another of their lines closer than
// `max_wall_thickness`, and at least two of their ends, and a quarter, lie that close to a wall
// line. Furniture parts and room outlines (closed, left out here) are not walls so drawn. The
// lines join drawing.walls and the layer's role becomes walls, by content. Returns the layers
// so taken.
std::vector<std::string> adopt_wall_continuations(DxfDrawing& drawing,
                                                  const std::vector<Path>& unassigned_lines,
                                                  double max_wall_thickness);

}  // namespace hycar::maps
