#include "hycar/maps/dxf_options.h"

namespace hycar::maps {

using config::Range;

const config::SectionSchema<DxfOptions>& DxfOptions::schema() {
  static const config::SectionSchema<DxfOptions> s{
      "dxf",
      "How a DXF blueprint is read: units, layer roles, tolerances",
      {
          {"units",
           config::enum_member<&DxfOptions::units>(),
           "",
           {},
           "drawing units; auto reads $INSUNITS (overruled, with a warning, when it makes the "
           "walls "
           "under 1 m across or many door-wide openings say otherwise), else takes unitless_as",
           drawing_unit_choices()},
          {"unitless_as",
           config::enum_member<&DxfOptions::unitless_as>(),
           "",
           {},
           "units of a file that declares none ($INSUNITS absent or 0); auto guesses them from "
           "the drawing's size (a building 3-300 m across) and door widths, with a warning",
           drawing_unit_choices()},
          {"layer_roles",
           config::enum_member<&DxfOptions::layer_roles>(),
           "",
           {},
           "patterns: only the *_layers lists give roles; auto: they decide first, then a layer "
           "they miss is named by its name in several languages (wall/Wand/mur/muro/pared/壁, "
           "door/Tür/porte/puerta/ドア, furniture/Möbel/mueble, 2X6 lumber, ELEC*, PLUMB*, ...), "
           "and a layer with an unknown name (layer 0 too) gets walls from its lines only if no "
           "layer holds walls, labels from its texts only if none holds labels; the inferred "
           "roles are printed and written into the effective config",
           layer_role_mode_choices()},
          {"wall_layers",
           &DxfOptions::wall_layers,
           "",
           {},
           "layers whose lines are wall faces (outlines)"},
          {"centerline_layers",
           &DxfOptions::centerline_layers,
           "",
           {},
           "layers whose lines are wall centre-lines, given wall_thickness"},
          {"wall_style",
           config::enum_member<&DxfOptions::wall_style>(),
           "",
           {},
           "how wall_layers draw walls: double (both faces), single (centre-lines, given "
           "wall_thickness), or auto: per layer, double when most of its length runs beside a "
           "parallel line closer than max_wall_thickness",
           wall_style_choices()},
          {"wall_thickness", &DxfOptions::wall_thickness, "m", Range::above(0),
           "thickness of centre-line walls"},
          {"door_layers",
           &DxfOptions::door_layers,
           "",
           {},
           "layers whose lines span doorways (portals between rooms)"},
          {"obstacle_layers",
           &DxfOptions::obstacle_layers,
           "",
           {},
           "layers whose closed outlines are obstacles: fixtures, or furniture to be mapped"},
          {"label_layers",
           &DxfOptions::label_layers,
           "",
           {},
           "layers whose TEXT/MTEXT name the rooms they stand in (texts only: the same layer may "
           "also be in a geometry list)"},
          {"region_layers",
           &DxfOptions::region_layers,
           "",
           {},
           "layers whose closed outlines delimit rooms"},
          {"ignore_layers",
           &DxfOptions::ignore_layers,
           "",
           {},
           "layers never read (dimensions, hatching)"},
          {"hatch_as_obstacles",
           &DxfOptions::hatch_as_obstacles,
           "",
           {},
           "read HATCH boundaries on non-ignored layers as obstacles"},
          {"arcs_are_doors",
           &DxfOptions::arcs_are_doors,
           "",
           {},
           "take quarter arcs on wall layers as door swings: doorway, not wall"},
          {"door_min_width", &DxfOptions::door_min_width, "m", Range::above(0),
           "smallest door-swing radius recognised as a door"},
          {"door_max_width", &DxfOptions::door_max_width, "m", Range::above(0),
           "largest door-swing radius recognised as a door"},
          {"max_opening_width", &DxfOptions::max_opening_width, "m", Range::above(0),
           "widest gap between wall ends closed as a door: past door_max_width, a garage or patio "
           "door or a wide passage between rooms; at or below door_max_width, none"},
          {"snap_tolerance", &DxfOptions::snap_tolerance, "m", Range::at_least(0),
           "endpoints closer than this are joined; dangling ends are extended by it"},
          {"arc_tolerance", &DxfOptions::arc_tolerance, "m", Range::above(0),
           "largest gap between an arc and the chords that replace it"},
          {"max_wall_thickness", &DxfOptions::max_wall_thickness, "m", Range::at_least(0),
           "closed areas narrower than this are wall bodies, not free space"},
          {"max_pier_thickness", &DxfOptions::max_pier_thickness, "m", Range::at_least(0),
           "a closed outline on a wall layer no thicker than this (twice its area over its "
           "perimeter), holding no label and no other wall line, is a pier or pillar: solid, and "
           "the gaps between piers are doorways"},
          {"open_side_share", &DxfOptions::open_side_share, "", Range::at_least(0),
           "the widest side the walls leave open (a plan of half a building, an outline with a "
           "side missing) that is closed by a line, with a warning, as a share of the walls' "
           "smaller extent; only a wall end that no other faces opens a side, and only sides "
           "that keep a twentieth of the walls' convex hull in; 0: none"},
          {"view", &DxfOptions::view, "", Range::between(0, 1000),
           "which of the separate drawings of a file to convert (from 1, largest first; hycar "
           "maps --views lists them); 0: the only one, or the largest when it is twice the area "
           "of the next, else the file is refused"},
          {"max_block_depth", &DxfOptions::max_block_depth, "", Range::between(1, 64),
           "deepest nesting of block INSERTs followed"},
      }};
  return s;
}

}  // namespace hycar::maps
