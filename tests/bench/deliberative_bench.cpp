// Speed of the deliberative layer's planners (issue 10), all timed in the same run on one core:
// the paper's planning experiment on the Trinity arena at 1 cm (ten destinations) and on
// office.dxf at 5 cm (20 cross-building pairs). Targets: mean gain of hierarchical over A* on the
// whole grid >= 80 % (Trinity) and >= 95 % (office); hierarchical >= 20x faster than MRPT's
// PlannerSimple2D on the office; hierarchical paths at most 1.05x the A* length.
//
// Each section prints the per-task medians (the experiment's own table) and then lets Catch time
// every planner over the whole task set.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "hycar/deliberative/crossing_distances.h"
#include "hycar/deliberative/global_planner.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/deliberative/region_router.h"
#include "hycar/experiment/planning_experiment.h"
#include "hycar/maps/environment.h"

using namespace hycar;
using deliberative::PlannerType;

namespace {

void bench_scenario(const char* file) {
  const auto sc =
      experiment::PlanningScenario::load(std::filesystem::path(HYCAR_SOURCE_DIR) / file);
  auto env = std::make_shared<const maps::Environment>(
      maps::Environment::build(sc.map_path, sc.maps, true));
  auto map = std::make_shared<const deliberative::PlanningMap>(env);
  const auto tasks = sc.tasks(*map);

  // Every crossing point's distance field, as the hierarchical planner computes them over its
  // routes.
  {
    const auto t0 = std::chrono::steady_clock::now();
    const deliberative::RegionRouter router(
        *map, sc.planner.route_cost,
        sc.planner.portal_point_spacing_radii * map->grid().robot_radius());
    deliberative::CrossingDistances fields(*map, router);
    for (std::size_t k = 0; k < router.points().size(); ++k)
      fields.ensure(static_cast<int>(k));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("\n%s: %zu crossing points, distance fields %.1f MiB, built in %.3f s\n",
                sc.name.c_str(), router.points().size(), fields.bytes() / 1048576.0, s);
  }

  const auto results = experiment::run_planning_experiment(sc, map, 10);
  std::printf("\n%s (%zu regions, %zu portals, %d x %d cells): median of 10 calls, ms\n",
              sc.name.c_str(), map->topology().regions().size(), map->portals().size(),
              map->grid().width(), map->grid().height());
  std::printf(
      "task  hier: dijkstra reduced  A*    plan  | astar plan | mrpt plan | gain   vs mrpt  "
      "length ratio\n");
  double dijkstra = 0, reduced = 0, speedup_mrpt = 0;
  for (std::size_t i = 0; i < results.tasks.size(); ++i) {
    const auto& r = results.tasks[i];
    const auto& h = r.hierarchical.median;
    const double hp = h.dijkstra + h.reduced_grid + h.astar;
    const double ap = r.astar.median.dijkstra + r.astar.median.reduced_grid + r.astar.median.astar;
    const double mp = r.mrpt.median.reduced_grid + r.mrpt.median.astar;
    std::printf("%3zu   %8.3f %8.3f %6.3f %6.3f | %10.3f | %9.3f | %5.1f%% %6.1fx  %.3f\n", i + 1,
                h.dijkstra, h.reduced_grid, h.astar, hp, ap, mp, 100 * r.gain, mp / hp,
                r.length_ratio);
    dijkstra += h.dijkstra / results.tasks.size();
    reduced += h.reduced_grid / results.tasks.size();
    speedup_mrpt += (mp / hp) / results.tasks.size();
  }
  std::printf(
      "mean gain over A* %.1f %% (plan phases), %.1f %% (with smoothing); mean Dijkstra "
      "%.3f ms, reduced grid %.3f ms; mean speed-up over MRPT %.1fx; length ratio mean "
      "%.3f, max %.3f\n",
      100 * results.mean_gain, 100 * results.mean_gain_total, dijkstra, reduced, speedup_mrpt,
      results.mean_length_ratio, results.max_length_ratio);

  for (PlannerType t : {PlannerType::Hierarchical, PlannerType::Astar, PlannerType::Mrpt}) {
    deliberative::PlannerOptions o = sc.planner;
    o.type = t;
    auto planner = deliberative::GlobalPlanner::create(o, map);
    const std::string name = sc.name + ": " + deliberative::to_string(t) + ", all " +
                             std::to_string(tasks.size()) + " tasks";
    BENCHMARK(name.c_str()) {
      double length = 0;
      for (const auto& task : tasks)
        length += planner->plan({task.from, task.to, nullptr}).length_m;
      return length;
    };
  }
}

}  // namespace

TEST_CASE("planning experiment: Trinity arena at 1 cm, ten destinations", "[bench][deliberative]") {
  bench_scenario("config/planning/trinity.ini");
}

TEST_CASE("planning experiment: office.dxf at 5 cm, 20 pairs", "[bench][deliberative]") {
  bench_scenario("config/planning/office.ini");
}
