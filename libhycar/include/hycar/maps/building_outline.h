#pragma once

namespace hycar::maps {

struct DxfDrawing;

// The building's outline drawn on a layer of its own: some plans draw the walls as piers with
// the doorways and windows as gaps between them, so that the walls alone do not close the
// facade, and give the building's extent as one closed outline on another layer (the
// Hôtel-Dieu's "Floor"). A closed outline on a layer of no role is taken for it when it hugs the
// walls: its bounding box within max(1 m, 2 %) of theirs on every side, at least 90 % of their
// vertices inside it, and most of its own vertices within `reach` (max_wall_thickness) of a wall
// line. It is then a wall line, and drawing.building_outline says which it was. A sheet frame is
// larger than the walls, a room's outline smaller, a roof's or a plot's off the walls.
void adopt_building_outline(DxfDrawing& drawing, double reach);

}  // namespace hycar::maps
