#pragma once

namespace hycar::maps {

struct DxfDrawing;
struct DxfOptions;

// Doorways drawn as symbols over walls that run on unbroken through them: many CAD plans draw
// the wall line through every doorway and mark the door by its swing and the jamb ticks across
// the wall (hal9k's single-line walls do so at all fifteen doors). The symbols are no walls:
//   - the wall lines along a swing's doorway (its hinge to its closed end), and the faces of a
//     double-line wall beside it on the side away from the swing, are cut over the doorway;
//   - the jamb ticks across the wall at the doorway's ends are removed;
//   - two ticks across one wall line, a door's width apart with no swing, mark a doorway too,
//     and the wall is cut between them.
// The cut ends then face each other across the opening, where find_wall_gaps takes them for a
// doorway like any other. Walls already broken at their doorways are left as they are.
void open_walls_at_doors(DxfDrawing& drawing, const DxfOptions& options);

}  // namespace hycar::maps
