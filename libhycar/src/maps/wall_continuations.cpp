#include "hycar/maps/wall_continuations.h"

#include <algorithm>
#include <map>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/segment_grid.h"
#include "hycar/maps/wall_pairing.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

bool near_a_line(const SegmentGrid& lines, const TPoint2D& q, double reach) {
  for (const std::size_t k : lines.near({q, q}, reach)) {
    const TSegment2D& s = lines.segments()[k];
    if (plane::distance_to_segment(q, s.point1, s.point2) <= reach)
      return true;
  }
  return false;
}

// How a layer's lines read: the share of their length paired as a wall's faces, and how many
// of their ends meet the walls.
struct Reading {
  double paired_share = 0;
  int ends = 0;
  int ends_on_walls = 0;

  bool continues_walls() const {
    return paired_share >= 0.5 && ends_on_walls >= 2 && 4 * ends_on_walls >= ends;
  }
};

Reading read_layer(const std::vector<const Path*>& paths, const SegmentGrid& walls, double reach) {
  Reading r;
  const SegmentGrid own(segments_of(paths), std::max(reach, 0.25));
  double total = 0, paired = 0;
  for (std::size_t i = 0; i < own.segments().size(); ++i) {
    total += own.segments()[i].length();
    paired += paired_length(own, i, reach, [](std::size_t) { return true; });
  }
  r.paired_share = total > 0 ? paired / total : 0.0;
  for (const Path* p : paths) {
    for (const TPoint2D& q : {p->points.front(), p->points.back()}) {
      ++r.ends;
      r.ends_on_walls += near_a_line(walls, q, reach) ? 1 : 0;
    }
  }
  return r;
}

void mark_as_walls(DxfDrawing& d, const std::string& layer, const Reading& r, std::size_t lines) {
  for (LayerRole& role : d.layer_roles) {
    if (role.layer != layer)
      continue;
    role.geometry = GeometryRole::Wall;
    role.source = RoleSource::Content;
    role.why = "content: " + std::to_string(lines) + " lines drawn as a wall's two faces, " +
               std::to_string(r.ends_on_walls) + " of their " + std::to_string(r.ends) +
               " ends on the walls";
  }
}

}  // namespace

std::vector<std::string> adopt_wall_continuations(DxfDrawing& d,
                                                  const std::vector<Path>& unassigned_lines,
                                                  double max_wall_thickness) {
  if (unassigned_lines.empty() || max_wall_thickness <= 0)
    return {};
  std::vector<const Path*> wall_paths;
  plane::Box extent;
  for (const auto* paths : {&d.walls, &d.centerline_walls}) {
    for (const Path& p : *paths) {
      wall_paths.push_back(&p);
      for (const TPoint2D& q : p.points)
        extent.add(q);
    }
  }
  if (wall_paths.empty())
    return {};
  const SegmentGrid walls(segments_of(wall_paths), std::max(max_wall_thickness, 0.25));
  std::map<std::string, std::vector<const Path*>> by_layer;
  for (const Path& p : unassigned_lines) {
    const bool inside = std::all_of(p.points.begin(), p.points.end(), [&](const TPoint2D& q) {
      return extent.holds(q, max_wall_thickness);
    });
    if (!p.closed && p.points.size() >= 2 && inside)
      by_layer[p.layer].push_back(&p);
  }
  std::vector<std::string> adopted;
  std::vector<Path> added;
  for (const auto& [layer, paths] : by_layer) {
    const Reading r = read_layer(paths, walls, max_wall_thickness);
    if (!r.continues_walls())
      continue;
    for (const Path* p : paths)
      added.push_back(*p);
    mark_as_walls(d, layer, r, paths.size());
    adopted.push_back(layer);
  }
  d.walls.insert(d.walls.end(), added.begin(), added.end());
  return adopted;
}

}  // namespace hycar::maps
