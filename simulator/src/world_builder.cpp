#include "simrob3d/world_builder.h"

#include <cmath>

#include "hycar/maps/environment.h"
#include "simrob3d/model_import.h"
#include "simrob3d/scenario.h"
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

}  // namespace

void build_world(World& world, const Scenario& sc, const hycar::maps::Environment& env) {
  if (!sc.world.model.empty()) {
    ModelImportOptions mo;
    mo.metres_per_unit = sc.world.model_metres_per_unit;
    mo.up_axis = sc.world.model_up_axis;
    mo.slice_height = sc.world.sensor_height;
    mo.memory.mib = sc.world.model_max_memory_mib;
    world.add_walls(slice_model(sc.resolve(sc.world.model), mo));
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
