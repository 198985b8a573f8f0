#include "hycar/maps/map_explanation.h"

#include <cstdio>
#include <set>

#include "hycar/maps/environment.h"
#include "hycar/maps/wall_style.h"

namespace hycar::maps {
namespace {

std::string format(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

std::string units_line(const DxfDrawing& d) {
  return "units: " + std::string(plural_name_of(d.units)) + " (" + d.units_source + ")";
}

// How the walls were read. Each layer's wall style is what its role says: faces of outlines
// for wall layers, centre-lines of wall_thickness for centre-line layers.
std::string wall_style_line(const DxfDrawing& d, const DxfOptions& o) {
  std::string outline, centre;
  for (const LayerRole& r : d.layer_roles) {
    if (r.geometry == GeometryRole::Wall)
      outline += (outline.empty() ? "" : ", ") + r.layer;
    if (r.geometry == GeometryRole::Centerline)
      centre += (centre.empty() ? "" : ", ") + r.layer;
  }
  std::string s = "wall style: " + std::to_string(d.walls.size()) + " wall faces (outlines)";
  if (!outline.empty())
    s += " on " + outline;
  if (!d.centerline_walls.empty() || !centre.empty()) {
    s += format(", %zu centre-lines given %.3g m", d.centerline_walls.size(), o.wall_thickness);
    if (!centre.empty())
      s += " on " + centre;
  }
  return s;
}

// Per wall layer, the style it was read in and the evidence for it, so that a user whose
// single-line layer was taken for double lines (or the reverse) sees why and what to set.
// A conversion that failed before its polygon map was made has none recorded: they are measured
// again from the drawing, as PolygonMap::from_drawing measured them first thing.
std::vector<std::string> layer_style_lines(const Environment& env, const DxfOptions& o) {
  const std::vector<LayerWallStyle> styles =
      env.polygons.wall_styles().empty()
          ? wall_styles_of(env.drawing.walls, o.wall_style, o.max_wall_thickness)
          : env.polygons.wall_styles();
  std::vector<std::string> lines;
  for (const LayerWallStyle& s : styles) {
    lines.push_back(format(
        "  layer %s: %s lines, %zu segments, %.0f %% of their length paired "
        "within %.3g m (%s)",
        s.layer.c_str(), name_of(s.style).c_str(), s.segments, 100 * s.paired_fraction,
        o.max_wall_thickness,
        o.wall_style == WallStyle::Auto ? "wall_style = auto: double when at least half is paired"
                                        : "set by [dxf] wall_style"));
  }
  return lines;
}

std::string rooms_line(const Environment& env) {
  const DxfDrawing& d = env.drawing;
  std::size_t swings = 0;
  for (const Door& door : d.doors)
    swings += door.from_swing_arc ? 1 : 0;
  std::string s =
      format("doors in the drawing: %zu (%zu from swing arcs, %zu door lines); %zu labels",
             d.doors.size(), swings, d.doors.size() - swings, d.labels.size());
  std::size_t gaps = 0, wide = 0;
  for (const Door& door : env.polygons.doors()) {
    gaps += door.from_wall_gap ? 1 : 0;
    wide += door.wide ? 1 : 0;
  }
  s += format(
      "; %zu wall gaps with nothing drawn across taken for doors (%zu wider than "
      "door_max_width)",
      gaps, wide);
  if (!env.topology)
    return s;
  std::set<int> rooms;
  std::size_t door_portals = 0, blocked = 0;
  for (const Region& r : env.topology->regions())
    rooms.insert(r.room);
  for (const RegionEdge& e : env.topology->edges()) {
    for (const Portal& p : e.portals) {
      door_portals += p.door ? 1 : 0;
      blocked += p.traversable ? 0 : 1;
    }
  }
  return s + format(
                 "; topology: %zu rooms in %zu regions, %zu door portals, %zu portals "
                 "narrower than the robot",
                 rooms.size(), env.topology->regions().size(), door_portals, blocked);
}

}  // namespace

std::vector<std::string> inferred_layer_lines(const Environment& env) {
  std::vector<std::string> lines;
  for (const LayerRole& r : env.drawing.layer_roles) {
    if (r.source == RoleSource::Name || r.source == RoleSource::Content)
      lines.push_back("layer " + r.describe());
  }
  return lines;
}

std::vector<std::string> explain(const Environment& env, const MapsConfig& config) {
  const DxfDrawing& d = env.drawing;
  std::vector<std::string> lines{units_line(d)};
  lines.push_back(format(
      "layer roles ([dxf] layer_roles = %s):",
      layer_role_mode_choices().at(static_cast<std::size_t>(config.dxf.layer_roles)).c_str()));
  for (const LayerRole& r : d.layer_roles)
    lines.push_back("  layer " + r.describe());
  if (!d.building_outline.empty())
    lines.push_back("building outline: " + d.building_outline);
  lines.push_back(wall_style_line(d, config.dxf));
  for (auto& line : layer_style_lines(env, config.dxf))
    lines.push_back(std::move(line));
  const DoorSymbols& sym = d.door_symbols;
  lines.push_back(format(
      "door symbols: %d swings drawn ajar; %d swings, %d jamb-tick pairs and %d door strokes cut "
      "a wall drawn on through their doorway",
      sym.ajar_swings, sym.swings_over_walls, sym.tick_pairs, sym.strokes));
  if (const auto& open = env.polygons.open_sides(); !open.empty()) {
    lines.push_back(
        format("open sides: %zu gaps where the walls stop closed by lines "
               "([dxf] open_side_share = %g; see the warning)",
               open.size(), config.dxf.open_side_share));
  }
  if (d.view > 0)
    lines.push_back(
        format("view: %d of the file's separate drawings (hycar maps --views)", d.view));
  lines.push_back(rooms_line(env));
  return lines;
}

}  // namespace hycar::maps
