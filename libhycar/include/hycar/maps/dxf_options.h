#pragma once

#include <string>
#include <vector>

#include "hycar/config/section_schema.h"
#include "hycar/maps/drawing_unit.h"
#include "hycar/maps/layer_roles.h"
#include "hycar/maps/wall_style.h"

namespace hycar::maps {

// [dxf]: how a blueprint is read. Layer lists hold glob patterns (`*`, `?`), matched without
// regard to case. TEXT and MTEXT are labels on layers label_layers match (unless ignore_layers
// do); every other entity takes the role of the first list its layer matches, in the order
// ignore, door, obstacle, region, centre-line wall, wall. With layer_roles = auto, layers no list
// matches get a role from their name or content (see infer_layer_roles).
struct DxfOptions {
  DrawingUnit units = DrawingUnit::Auto;
  DrawingUnit unitless_as = DrawingUnit::Auto;
  LayerRoleMode layer_roles = LayerRoleMode::Auto;
  std::vector<std::string> wall_layers = {"WALL*", "A-WALL*"};
  std::vector<std::string> centerline_layers = {};
  WallStyle wall_style = WallStyle::Auto;
  double wall_thickness = 0.1;
  std::vector<std::string> door_layers = {"DOOR*", "A-DOOR*"};
  std::vector<std::string> obstacle_layers = {"OBST*", "A-EQPM*"};
  std::vector<std::string> label_layers = {"LABEL*", "A-ANNO*", "TEXT*", "A-AREA-IDEN*"};
  std::vector<std::string> region_layers = {"REGION*", "A-AREA"};
  std::vector<std::string> ignore_layers = {"DIM*", "A-DIMS*", "DEFPOINTS", "*HATCH*", "MARK*"};
  bool hatch_as_obstacles = false;
  bool arcs_are_doors = true;
  double door_min_width = 0.3;
  double door_max_width = 2.0;
  double max_opening_width = 6.0;
  double snap_tolerance = 0.005;
  double arc_tolerance = 0.002;
  double max_wall_thickness = 0.35;
  double max_pier_thickness = 1.6;
  double open_side_share = 0.33;
  int max_block_depth = 16;
  int view = 0;

  static const config::SectionSchema<DxfOptions>& schema();
};

}  // namespace hycar::maps
