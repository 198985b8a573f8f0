#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPolygon2D.h>
#include <mrpt/math/TSegment2D.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hycar/maps/door.h"
#include "hycar/maps/drawing_unit.h"
#include "hycar/maps/layer_roles.h"
#include "hycar/maps/map_label.h"

namespace hycar::maps {

struct DxfOptions;

// How the doors drawn as symbols were read (see door_symbols.h), for --explain.
struct DoorSymbols {
  int ajar_swings = 0;        // arcs of door radius other than quarter circles taken for swings
  int swings_over_walls = 0;  // swings whose doorway was cut through a wall drawn on through it
  int tick_pairs = 0;         // doorways marked by two jamb ticks
  int strokes = 0;            // doorways marked by a stroke across the wall
};

// A chain of points in metres; arcs and bulges are already replaced by chords.
struct Path {
  std::vector<mrpt::math::TPoint2D> points;
  bool closed = false;
  std::string layer;  // where it was drawn: wall style is decided per layer

  // Its straight pieces in order, the closing one included, without zero-length ones.
  std::vector<mrpt::math::TSegment2D> segments() const;
};

// The straight pieces of all the paths, in order.
std::vector<mrpt::math::TSegment2D> segments_of(const std::vector<const Path*>& paths);
std::vector<mrpt::math::TSegment2D> segments_of(const std::vector<Path>& paths);

// What a blueprint holds once blocks are expanded, units converted and every entity sorted by
// the role of its layer. Geometry only: free space is computed from it by PolygonMap. Layer
// names and texts are printable UTF-8 (see DrawingText).
struct DxfDrawing {
  std::string file;
  DrawingUnit units = DrawingUnit::Auto;  // the unit the drawing was read in
  std::string units_source;               // "$INSUNITS 4", "[dxf] units", "guessed: ..."
  double metres_per_unit = 1.0;

  std::vector<Path> walls;             // wall faces (outline style)
  std::vector<Path> centerline_walls;  // wall centre-lines, to be given wall_thickness
  std::vector<Path> obstacles;         // furniture linework; closed areas become obstacles
  std::vector<Path> region_outlines;   // room outlines
  std::vector<Door> doors;
  std::vector<MapLabel> labels;
  // Closed outlines on layers of no role, kept for find_building_outline; and what it took, if
  // anything ("layer Floor: ...").
  std::vector<Path> unassigned_outlines;
  std::string building_outline;
  DoorSymbols door_symbols;
  int view = 0;  // the view of several kept (from 1), or 0 when the file holds one

  std::map<std::string, int> entities_read;      // by DXF entity type
  std::map<std::string, int> entities_by_layer;  // every layer seen, used or not
  std::vector<LayerRole> layer_roles;            // every layer's role and where it came from
  std::vector<std::string> warnings;
};

// Reads an ASCII DXF with dxflib. Throws InputError (naming the file, and the entity or line
// where known) for a missing, empty, truncated or non-DXF file, unsupported units, undeclared
// units no guess can make a building of, recursive blocks, or a drawing with no wall geometry.
// With `choose_view` false every view of the file is kept (for listing them, see find_views).
DxfDrawing read_dxf(const std::filesystem::path& path, const DxfOptions& options,
                    bool choose_view = true);

}  // namespace hycar::maps
