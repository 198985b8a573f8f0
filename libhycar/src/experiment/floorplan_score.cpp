#include "hycar/experiment/floorplan_score.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "hycar/deliberative/global_planner.h"
#include "hycar/deliberative/place.h"
#include "hycar/deliberative/planner_options.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/map_outputs.h"
#include "hycar/maps/maps_config.h"
#include "hycar/maps/topo_map.h"

namespace hycar::experiment {
namespace fs = std::filesystem;

namespace {

std::string format(const char* pattern, auto... values) {
  char buf[256];
  std::snprintf(buf, sizeof buf, pattern, values...);
  return buf;
}

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// A refusal as the table shows it: the first line, without the plan's path, which the row names.
std::string refusal(const InputError& e, const fs::path& dxf) {
  std::string line = first_line(e.what());
  const std::string own = dxf.string() + ": ";
  if (line.rfind(own, 0) == 0)
    line.erase(0, own.size());
  return line;
}

// The configuration hycar-dxf2topo converts with when given no --config but --resolution 0.05:
// every module's defaults, as an empty file loads them, at 5 cm cells.
maps::MapsConfig default_config() {
  maps::MapsConfig c = maps::MapsConfig::load(config::ConfigFile());
  c.grid.resolution = kFloorplanResolution;
  return c;
}

// As the command line hands a point to hycar plan: three decimals.
std::string place_text(const mrpt::math::TPoint2D& p) {
  return format("%.3f,%.3f", p.x, p.y);
}

// The paths hycar plan PLAN --from A --to B --resolution 0.05 --robot-radius 0.15 finds (exit
// 0): the blueprint converted at that robot radius, both places accepted, a path found. The
// conversion is one for all pairs: it is deterministic, and the same for each call of hycar plan.
int plan_paths(const FloorplanCheck& check, const fs::path& dxf) {
  if (check.paths.empty())
    return 0;
  maps::MapsConfig config = default_config();
  config.grid.robot_radius = kFloorplanRobotRadius;
  std::shared_ptr<const maps::Environment> env;
  try {
    env = std::make_shared<const maps::Environment>(maps::Environment::build(dxf, config, true));
  } catch (const std::exception&) {
    return 0;
  }
  const auto map = std::make_shared<const deliberative::PlanningMap>(env);
  const auto options = deliberative::PlannerOptions::schema().load(config::ConfigFile());
  int found = 0;
  for (const auto& [a, b] : check.paths) {
    try {
      const auto start =
          deliberative::resolve_place(*map, nullptr, place_text(a), {.entity = "--from"}, "start");
      const auto goal =
          deliberative::resolve_place(*map, nullptr, place_text(b), {.entity = "--to"}, "goal");
      // A planner of its own per pair, as each hycar plan starts afresh.
      auto planner = deliberative::GlobalPlanner::create(options, map);
      if (planner->plan({start, goal, nullptr}).found)
        ++found;
    } catch (const std::exception&) {
      // A place in a wall or outside the map: hycar plan refuses it, so no path.
    }
  }
  return found;
}

}  // namespace

ConnectedShare largest_connected_share(const maps::TopoMap& topo) {
  const auto& regions = topo.regions();
  std::vector<int> parent(regions.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      auto& p = parent[static_cast<std::size_t>(i)];
      p = parent[static_cast<std::size_t>(p)];
      i = p;
    }
    return i;
  };
  for (const auto& e : topo.edges()) {
    if (e.traversable)
      parent[static_cast<std::size_t>(find(e.from))] = find(e.to);
  }
  ConnectedShare c;
  std::vector<double> component(regions.size(), 0.0);
  for (const auto& r : regions) {
    c.free_area += r.area;
    component[static_cast<std::size_t>(find(r.id))] += r.area;
  }
  if (c.free_area > 0)
    c.share = *std::max_element(component.begin(), component.end()) / c.free_area;
  return c;
}

std::vector<std::string> failed_checks(const FloorplanCheck& check, const FloorplanMeasures& m) {
  std::vector<std::string> bad;
  auto within = [&](double got, double want) {
    return std::abs(got - want) <= check.extent_tol * want + 0.3;
  };
  if (!within(m.extent_x, check.extent_x) || !within(m.extent_y, check.extent_y)) {
    bad.push_back(format("extent %.1fx%.1f (want %gx%g)", m.extent_x, m.extent_y, check.extent_x,
                         check.extent_y));
  }
  if (!(check.free_area_min <= m.free_area && m.free_area <= check.free_area_max)) {
    bad.push_back(
        format("free %.0f m2 (want %g-%g)", m.free_area, check.free_area_min, check.free_area_max));
  }
  if (m.regions < static_cast<std::size_t>(check.min_regions))
    bad.push_back(format("regions %zu < %d", m.regions, check.min_regions));
  if (check.connected_fraction_min && m.connected_share < *check.connected_fraction_min)
    bad.push_back(format("connected %.2f < %g", m.connected_share, *check.connected_fraction_min));
  if (m.paths_ok < m.paths_total)
    bad.push_back(format("paths %d/%d", m.paths_ok, m.paths_total));
  return bad;
}

FloorplanScore score_floorplan(const FloorplanEntry& entry, const fs::path& plan_dir,
                               const std::optional<fs::path>& outputs) {
  const auto start = std::chrono::steady_clock::now();
  FloorplanScore s;
  auto done = [&] {
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
  };
  const fs::path dxf = plan_dir / entry.file;
  std::error_code ec;
  if (!fs::exists(dxf, ec)) {
    s.error = "missing file " + dxf.string();
    return done();
  }
  std::optional<maps::Environment> env;
  try {
    env.emplace(maps::Environment::build(dxf, default_config(), true));
  } catch (const InputError& e) {
    s.refused = true;
    s.error = refusal(e, dxf);
    s.pass = entry.verdict == FloorplanVerdict::Unreasonable;
    return done();
  } catch (const std::exception& e) {
    s.error = "internal error: " + first_line(e.what());
    return done();
  }
  s.converted = true;
  if (outputs)
    maps::write_map_outputs(*env, *outputs, {.grid = true, .topology = true});

  FloorplanMeasures& m = s.measured;
  m.extent_x = env->grid.width() * env->grid.resolution();
  m.extent_y = env->grid.height() * env->grid.resolution();
  const ConnectedShare c = largest_connected_share(*env->topology);
  m.free_area = c.free_area;
  m.connected_share = c.share;
  m.regions = env->topology->regions().size();
  env.reset();  // before the second conversion, so that both are never held at once
  m.paths_total = static_cast<int>(entry.check.paths.size());
  m.paths_ok = plan_paths(entry.check, dxf);
  s.failed = failed_checks(entry.check, m);
  s.pass = s.failed.empty();
  return done();
}

}  // namespace hycar::experiment
