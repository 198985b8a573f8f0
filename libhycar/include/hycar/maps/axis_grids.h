#pragma once

namespace hycar::maps {

struct DxfDrawing;

// Leaves out the axis grids that layers of unknown name hold: a grid is lines that cross each
// other through and through (a 910 mm module grid drawn over a house's plan, framing and
// elevations alike), where walls meet at their ends. A layer whose walls came from its content
// alone, with at least 8 lines of which half cross 3 or more of its other lines away
// from both ends, is a grid: its lines are dropped, with a warning. A layer named for walls is
// never dropped.
void drop_axis_grids(DxfDrawing& drawing);

}  // namespace hycar::maps
