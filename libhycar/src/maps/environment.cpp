#include "hycar/maps/environment.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include "hycar/core/input_error.h"
#include "hycar/core/progress.h"

namespace hycar::maps {
namespace {

template <class F>
auto timed(double& seconds, F&& f) {
  const auto start = std::chrono::steady_clock::now();
  auto result = f();
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// The walls' bounding box is within the polygon map's extent (which covers the walls, and the
// bodies of centre-lines besides), so a grid too large for it is too large for the map.
void check_wall_extent(const DxfDrawing& drawing, const GridOptions& grid) {
  const double inf = std::numeric_limits<double>::infinity();
  mrpt::math::TPoint2D lo{inf, inf}, hi{-inf, -inf};
  for (const auto* paths : {&drawing.walls, &drawing.centerline_walls}) {
    for (const auto& p : *paths) {
      for (const auto& q : p.points) {
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
      }
    }
  }
  if (lo.x <= hi.x && lo.y <= hi.y)
    GridMap::check_extent(lo, hi, grid);
}

// "the walls leave the building open where they stop (12 gaps, 31.4 m in all), closed by lines
// for its interior, the widest 7.8 m from (5.50, 11.30) to (3.60, 3.80); set [dxf]
// open_side_share = 0 to keep them open"
std::string open_sides_warning(const std::vector<mrpt::math::TSegment2D>& sides) {
  double length = 0;
  for (const auto& s : sides)
    length += s.length();
  const auto widest =
      std::max_element(sides.begin(), sides.end(),
                       [](const auto& a, const auto& b) { return a.length() < b.length(); });
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "the walls leave the building open where they stop (%zu gap%s, %.1f m in all), "
                "closed by lines for its interior, the widest %.1f m from (%.2f, %.2f) to "
                "(%.2f, %.2f); set [dxf] open_side_share = 0 to keep them open",
                sides.size(), sides.size() == 1 ? "" : "s", length, widest->length(),
                widest->point1.x, widest->point1.y, widest->point2.x, widest->point2.y);
  return buf;
}

}  // namespace

Environment Environment::build(const std::filesystem::path& dxf, const MapsConfig& config,
                               bool with_topology, Progress* progress,
                               const std::function<void(const Environment&)>& on_failure) {
  auto step = [&](const char* stage) {
    if (progress)
      progress->advance(1, stage);
  };
  Environment env;
  bool drawing_read = false;
  try {
    step("reading DXF");
    env.drawing = timed(env.timings.read_s, [&] { return read_dxf(dxf, config.dxf); });
    drawing_read = true;
    check_wall_extent(env.drawing, config.grid);
    step("free space (CGAL)");
    env.polygons = timed(env.timings.polygons_s,
                         [&] { return PolygonMap::from_drawing(env.drawing, config.dxf); });
    if (!env.polygons.open_sides().empty())
      env.drawing.warnings.push_back(open_sides_warning(env.polygons.open_sides()));
    step("grid");
    env.grid =
        timed(env.timings.grid_s, [&] { return GridMap::rasterize(env.polygons, config.grid); });
    if (with_topology) {
      step("topology");
      env.topology = timed(env.timings.topology_s,
                           [&] { return TopoMap::build(env.polygons, env.grid, config.topology); });
    }
  } catch (const InputError& e) {
    // Only once the drawing was read is there anything inferred to show.
    if (on_failure && drawing_read)
      on_failure(env);
    // A limit hit by this blueprint (the grid's memory cap) is reported against it.
    throw e.in_file(dxf.string());
  }
  return env;
}

std::string Environment::summary() const {
  const auto lo = polygons.min_corner(), hi = polygons.max_corner();
  char buf[256];
  std::snprintf(buf, sizeof buf, "extent %.2f x %.2f m, free %.2f m2, %dx%d cells (%zu free)",
                hi.x - lo.x, hi.y - lo.y, polygons.free_area(), grid.width(), grid.height(),
                grid.free_cell_count());
  std::string s = buf;
  if (topology) {
    std::snprintf(buf, sizeof buf, ", %zu regions, %zu edges, %zu portals",
                  topology->regions().size(), topology->edges().size(), topology->portal_count());
    s += buf;
  }
  const std::string inferred = inferred_roles_summary(drawing.layer_roles);
  if (!inferred.empty())
    s += ", " + inferred;
  std::snprintf(buf, sizeof buf, ", %.3f s", timings.total());
  return s + buf;
}

}  // namespace hycar::maps
