#include "simrob3d/world_builder.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "hycar/core/input_error.h"
#include "hycar/maps/environment.h"
#include "simrob3d/model_import.h"
#include "simrob3d/scenario.h"
#include "simrob3d/triangle_bvh.h"
#include "simrob3d/world.h"

namespace simrob3d {

namespace {

std::vector<Ring> rings_from_map(const hycar::maps::PolygonMap& map) {
  std::vector<Ring> rings;
  const auto lo = map.min_corner(), hi = map.max_corner();
  rings.push_back(
      {{lo.x - 1, lo.y - 1}, {hi.x + 1, lo.y - 1}, {hi.x + 1, hi.y + 1}, {lo.x - 1, hi.y + 1}});
  for (const auto& poly : map.free_space()) {
    rings.emplace_back(poly.outer.begin(), poly.outer.end());
    for (const auto& h : poly.holes)
      rings.emplace_back(h.begin(), h.end());
  }
  return rings;
}

// The heights the body's band [bottom, top] is cut at: its ends, every height in it where the
// model has a vertex (just above, as slice_mesh counts a vertex on the plane) and the middles
// between, so that each run of heights without a vertex, where a cut changes only by sliding
// along slanted faces, is cut at both ends and inside. At most kMaxCuts, evenly, for a model
// with vertices at more heights than that.
std::vector<double> band_heights(const ModelMesh& mesh, double bottom, double top) {
  constexpr std::size_t kMaxCuts = 33;
  std::set<double> levels{bottom, top};
  for (const auto& t : mesh.triangles) {
    for (const auto& p : t.p) {
      const double h = p.z - mesh.floor;
      if (h > bottom && h < top)
        levels.insert(h);
    }
  }
  std::vector<double> heights(levels.begin(), levels.end());
  for (std::size_t i = 0, n = heights.size(); i + 1 < n; ++i)
    heights.push_back((heights[i] + heights[i + 1]) / 2);
  if (heights.size() > kMaxCuts) {
    heights.clear();
    for (std::size_t i = 0; i < kMaxCuts; ++i)
      heights.push_back(bottom + (top - bottom) * static_cast<double>(i) / (kMaxCuts - 1));
  }
  std::sort(heights.begin(), heights.end());
  return heights;
}

// A world from a 3-D model: the body meets the union of the model's cuts over its band, each
// sensor sees the cut at its own height and, off it, the model's surface without its floor.
void build_model_world(World& world, const Scenario& sc) {
  const auto file = sc.resolve(sc.world.model);
  ModelImportOptions mo;
  mo.metres_per_unit = sc.world.model_metres_per_unit;
  mo.up_axis = sc.world.model_up_axis;
  mo.slice_height = sc.world.sensor_height;
  mo.memory.mib = sc.world.model_max_memory_mib;
  const ModelMesh mesh = import_model(file, mo);
  const auto sensors = sc.sensors();
  const double bare = sc.world.sensor_height;
  const double top = sc.robot.body_top(sensors, bare);
  const double bottom = std::min(sc.robot.body_bottom(sensors, bare), top);
  bool met = false;
  for (const double h : band_heights(mesh, bottom, top)) {
    auto rings = slice_mesh(mesh, h);
    met = met || !rings.empty();
    if (!rings.empty())
      world.add_walls(rings);
  }
  if (!met) {
    throw hycar::InputError({.file = file.string()},
                            "nothing of the model stands between " + std::to_string(bottom) +
                                " and " + std::to_string(top) +
                                " m above its floor, where the robot's body is");
  }
  mrpt::math::TPoint2D lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (const auto& t : mesh.triangles) {
    for (const auto& p : t.p) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
  }
  world.set_bounds(lo, hi);
  std::set<double> mounts;
  for (const auto& s : sensors)
    mounts.insert(s.z);
  for (const double h : mounts)
    world.add_sensing_plane(h, slice_mesh(mesh, h));
  // The floor returns no echo: a sonar's lower rays would otherwise answer on every cycle.
  std::vector<ModelTriangle> surface;
  for (const auto& t : mesh.triangles) {
    const bool floor = std::all_of(std::begin(t.p), std::end(t.p),
                                   [&](const ModelPoint& p) { return p.z - mesh.floor < 1e-6; });
    if (!floor)
      surface.push_back(t);
  }
  world.set_surface(std::make_shared<const TriangleBvh>(std::move(surface)), mesh.floor);
}

}  // namespace

void build_world(World& world, const Scenario& sc, const hycar::maps::Environment& env) {
  if (!sc.world.model.empty()) {
    build_model_world(world, sc);
  } else if (!sc.world.world_dxf.empty()) {
    const auto world_env =
        hycar::maps::Environment::build(sc.resolve(sc.world.world_dxf), sc.maps, false);
    world.add_walls(rings_from_map(world_env.polygons));
  } else {
    world.add_walls(rings_from_map(env.polygons));
  }
  for (const auto& o : sc.obstacles)
    world.add_obstacle(o);
  for (const auto& e : sc.events)
    world.schedule(e);
  world.place_robot(sc.robot.length, sc.robot.width,
                    {sc.robot.start_x, sc.robot.start_y, sc.robot.start_theta_deg * M_PI / 180});
}

}  // namespace simrob3d
