#include "hycar/maps/drawing_views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using plane::Box;

// Lines closer than this belong to one drawing. The views of a sheet stand apart by more (the
// house's plan and framing layouts by 1.7 m); the walls of one building meet.
constexpr double kViewGap = 1.0;
constexpr double kBuildingAcross = 3.0;
// A drawing encloses something: a lone line, however long (a stray diagonal 56 km across), is
// none.
constexpr std::size_t kMinSegments = 4;

std::size_t find(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

std::vector<const Path*> wall_paths(const DxfDrawing& d) {
  std::vector<const Path*> out;
  for (const auto* paths : {&d.walls, &d.centerline_walls}) {
    for (const Path& p : *paths)
      out.push_back(&p);
  }
  return out;
}

// Keeps the paths some point of which lies in the box.
void keep_in(std::vector<Path>& paths, const Box& box) {
  paths.erase(std::remove_if(paths.begin(), paths.end(),
                             [&](const Path& p) {
                               return std::none_of(
                                   p.points.begin(), p.points.end(),
                                   [&](const TPoint2D& q) { return box.holds(q, kViewGap); });
                             }),
              paths.end());
}

}  // namespace

std::string DrawingView::describe() const {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.1f x %.1f m at (%.1f, %.1f), %d doors", max.x - min.x,
                max.y - min.y, min.x, min.y, doors);
  return buf;
}

std::vector<DrawingView> find_views(const DxfDrawing& drawing) {
  const std::vector<const Path*> paths = wall_paths(drawing);
  std::vector<mrpt::math::TSegment2D> segments;
  std::vector<std::size_t> owner;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (const auto& s : paths[i]->segments()) {
      segments.push_back(s);
      owner.push_back(i);
    }
  }
  std::vector<std::size_t> parent(paths.size());
  std::iota(parent.begin(), parent.end(), 0);
  const SegmentGrid grid(segments, kViewGap);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    for (const std::size_t j : grid.near(segments[k], kViewGap))
      parent[find(parent, owner[k])] = find(parent, owner[j]);
  }
  std::vector<Box> boxes(paths.size());
  std::vector<double> length(paths.size(), 0.0);
  std::vector<std::size_t> count(paths.size(), 0);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::size_t r = find(parent, i);
    for (const auto& q : paths[i]->points)
      boxes[r].add(q);
    for (const auto& s : paths[i]->segments()) {
      length[r] += s.length();
      ++count[r];
    }
  }
  // Clusters whose extents overlap are one drawing: the walls of one building need not meet
  // (a free-standing partition, piers across an open hall), the views of a sheet stand apart.
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (find(parent, i) == i)
      roots.push_back(i);
  }
  // Swept along x, so that a drawing of many small clusters (columns, a fuzzer's thousand
  // strokes) is merged in n log n per pass, not n squared.
  for (bool merged = true; merged;) {
    merged = false;
    std::sort(roots.begin(), roots.end(),
              [&](std::size_t a, std::size_t b) { return boxes[a].min.x < boxes[b].min.x; });
    std::vector<bool> gone(roots.size(), false);
    for (std::size_t a = 0; a < roots.size(); ++a) {
      if (gone[a])
        continue;
      Box& x = boxes[roots[a]];
      for (std::size_t b = a + 1; b < roots.size() && boxes[roots[b]].min.x <= x.max.x + kViewGap;
           ++b) {
        const Box& y = boxes[roots[b]];
        if (gone[b] || x.max.y + kViewGap < y.min.y || y.max.y + kViewGap < x.min.y)
          continue;
        x.add(y.min);
        x.add(y.max);
        length[roots[a]] += length[roots[b]];
        count[roots[a]] += count[roots[b]];
        gone[b] = merged = true;
      }
    }
    std::size_t k = 0;
    roots.erase(std::remove_if(roots.begin(), roots.end(), [&](std::size_t) { return gone[k++]; }),
                roots.end());
  }
  std::vector<DrawingView> views;
  for (const std::size_t i : roots) {
    const Box& b = boxes[i];
    if (std::max(b.max.x - b.min.x, b.max.y - b.min.y) >= kBuildingAcross &&
        count[i] >= kMinSegments)
      views.push_back({b.min, b.max, length[i]});
  }
  for (DrawingView& v : views) {
    Box box;
    box.add(v.min);
    box.add(v.max);
    v.doors = static_cast<int>(
        std::count_if(drawing.doors.begin(), drawing.doors.end(), [&](const Door& door) {
          return box.holds(plane::midpoint(door.opening.point1, door.opening.point2));
        }));
  }
  // In reading order, as a sheet is read: by rows from the top (views whose top edges lie in
  // one 5 m band), left to right along a row.
  const auto row = [](const DrawingView& v) { return std::floor(v.max.y / 5.0); };
  std::sort(views.begin(), views.end(), [&](const DrawingView& a, const DrawingView& b) {
    return row(a) != row(b) ? row(a) > row(b) : a.min.x < b.min.x;
  });
  return views;
}

void choose_view(DxfDrawing& d, const DxfOptions& o) {
  const std::vector<DrawingView> views = find_views(d);
  if (views.empty() || (views.size() == 1 && o.view <= 1))
    return;
  std::string list;
  for (std::size_t k = 0; k < views.size(); ++k)
    list += (k ? "; " : "") + std::to_string(k + 1) + ": " + views[k].describe();
  if (o.view > static_cast<int>(views.size())) {
    throw InputError({.file = d.file, .entity = "[dxf] view"},
                     "is " + std::to_string(o.view) + " but the drawing holds " +
                         std::to_string(views.size()) + " views (" + list + ")");
  }
  std::vector<std::size_t> by_area(views.size());
  std::iota(by_area.begin(), by_area.end(), 0);
  std::stable_sort(by_area.begin(), by_area.end(),
                   [&](std::size_t a, std::size_t b) { return views[a].area() > views[b].area(); });
  std::size_t pick = by_area[0];
  if (o.view >= 1) {
    pick = static_cast<std::size_t>(o.view - 1);
  } else if (views[by_area[0]].area() < 2 * views[by_area[1]].area()) {
    throw InputError({.file = d.file}, "the drawing holds " + std::to_string(views.size()) +
                                           " separate drawings of like size (" + list +
                                           "); pick one with --view K or [dxf] view");
  } else if (const auto doors = std::max_element(
                 views.begin(), views.end(),
                 [](const DrawingView& a, const DrawingView& b) { return a.doors < b.doors; });
             doors->doors > views[pick].doors) {
    // An elevation or a section may be the largest drawing of a sheet; a floor plan shows doors.
    throw InputError({.file = d.file},
                     "the drawing holds " + std::to_string(views.size()) +
                         " separate drawings, and the largest shows fewer doors than another (" +
                         list +
                         "): a section or an elevation? pick one with --view K or [dxf] view");
  } else {
    d.warnings.push_back("the drawing holds " + std::to_string(views.size()) +
                         " separate drawings; converting the largest, " + std::to_string(pick + 1) +
                         " (" + list + "); --view K or [dxf] view picks another");
  }
  Box box;
  box.add(views[pick].min);
  box.add(views[pick].max);
  d.view = static_cast<int>(pick) + 1;
  for (auto* paths : {&d.walls, &d.centerline_walls, &d.obstacles, &d.region_outlines})
    keep_in(*paths, box);
  d.doors.erase(
      std::remove_if(d.doors.begin(), d.doors.end(),
                     [&](const Door& door) { return !box.holds(door.opening.point1, kViewGap); }),
      d.doors.end());
  d.labels.erase(std::remove_if(d.labels.begin(), d.labels.end(),
                                [&](const MapLabel& l) { return !box.holds(l.position, 0.0); }),
                 d.labels.end());
}

}  // namespace hycar::maps
