#include "plan_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"
#include "hycar/core/progress.h"
#include "hycar/core/staged_outputs.h"
#include "hycar/deliberative/global_planner.h"
#include "hycar/deliberative/hierarchical_planner.h"
#include "hycar/deliberative/place.h"
#include "hycar/deliberative/plan_export.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/experiment/planning_experiment.h"
#include "simrob3d/kinematics.h"
#include "simrob3d/scenario.h"

namespace hycar::cli {

namespace fs = std::filesystem;
using deliberative::PlannerType;

CLI::App* add_plan_command(CLI::App& app, PlanArgs& args) {
  auto* cmd = app.add_subcommand("plan", "Plan a path on a blueprint from a start to a goal");
  cmd->add_option("map", args.map, "DXF blueprint")->capture_default_str();
  cmd->add_option("--from", args.from, "start: X,Y in metres or a region label")->required();
  cmd->add_option("--to", args.to, "goal: X,Y in metres or a region label")->required();
  cmd->add_option("--planner", args.planner, "hierarchical, astar or mrpt (overrides [planner])")
      ->check(CLI::IsMember({"hierarchical", "astar", "mrpt"}));
  cmd->add_flag("--compare", args.compare, "also run the other two planners and compare");
  cmd->add_option("--block", args.blocks,
                  "X0,Y0,X1,Y1: a box the map does not show, put into the obstacle overlay "
                  "(repeatable)");
  cmd->add_option("-o,--out", args.out, "output directory (default results/plan/<map>)");
  add_map_options(*cmd, args.map_options,
                  "INI file with [dxf], [grid], [topology], [planner] and [robot] sections");
  return cmd;
}

namespace {

// The loaded scenario-level options a plan needs besides the maps.
struct PlanSetup {
  maps::MapsConfig maps;
  deliberative::PlannerOptions planner;
  double robot_min_radius = 0;
};

PlanSetup load_setup(const PlanArgs& args) {
  config::ConfigFile file;
  PlanSetup s;
  s.maps = load_checked_maps_config(args.map_options, &file);
  s.planner = deliberative::PlannerOptions::schema().load(file);
  if (args.planner)
    s.planner.type = deliberative::planner_type_from(*args.planner);
  const auto robot = simrob3d::RobotOptions::schema().load(file);
  s.robot_min_radius = simrob3d::Kinematics::create(robot.kinematics_spec())->min_turn_radius();
  return s;
}

void print_path(const deliberative::PlanRecord& r) {
  const auto& p = r.path;
  if (!p.found) {
    std::printf("%-12s no path\n", r.planner.c_str());
    return;
  }
  std::printf(
      "%-12s %.3f m, %zu waypoints, %zu regions, %lld cells expanded, clearance %.3f m, "
      "%.3f ms (dijkstra %.3f, reduced grid %.3f, search %.3f, smoothing %.3f)\n",
      r.planner.c_str(), p.length_m, p.waypoints.size(), p.region_route.size(),
      static_cast<long long>(p.expanded_cells), p.min_clearance_m, p.time.total, p.time.dijkstra,
      p.time.reduced_grid, p.time.astar, p.time.smoothing);
}

// The --block boxes as an overlay, or null without any.
std::shared_ptr<const deliberative::ObstacleOverlay> overlay_of(const PlanArgs& args,
                                                                const maps::GridMap& grid) {
  if (args.blocks.empty())
    return nullptr;
  auto overlay = std::make_shared<deliberative::ObstacleOverlay>(grid);
  for (const auto& b : args.blocks) {
    std::string text = b;
    std::replace(text.begin(), text.end(), ',', ' ');
    std::istringstream in(text);
    double v[4];
    std::string rest;
    if (!(in >> v[0] >> v[1] >> v[2] >> v[3]) || (in >> rest) ||
        !std::all_of(v, v + 4, [](double x) { return std::isfinite(x); })) {
      throw InputError({.entity = "--block"},
                       "'" + b + "' is not a box: expected X0,Y0,X1,Y1 in metres");
    }
    overlay->add_box({v[0], v[1]}, {v[2], v[3]});
  }
  return overlay;
}

}  // namespace

int run_plan(const PlanArgs& args) {
  const fs::path dxf = shipped_file(args.map);
  const PlanSetup setup = load_setup(args);
  const fs::path out =
      args.out.empty() ? fs::path("results/plan") / dxf.stem() : fs::path(args.out);
  check_directory_creatable(out);

  Progress progress("plan", 6);
  auto env = std::make_shared<const maps::Environment>(
      maps::Environment::build(dxf, setup.maps, true, &progress));
  progress.advance(1, "planning");
  auto map = std::make_shared<const deliberative::PlanningMap>(env);
  const auto overlay = overlay_of(args, env->grid);
  const auto start =
      deliberative::resolve_place(*map, overlay.get(), args.from, {.entity = "--from"}, "start");
  const auto goal =
      deliberative::resolve_place(*map, overlay.get(), args.to, {.entity = "--to"}, "goal");

  const PlannerType chosen = setup.planner.type;
  std::vector<PlannerType> order{chosen};
  if (args.compare) {
    for (PlannerType t : {PlannerType::Hierarchical, PlannerType::Astar, PlannerType::Mrpt}) {
      if (t != chosen)
        order.push_back(t);
    }
  }
  std::vector<deliberative::PlanRecord> records;
  for (PlannerType t : order) {
    deliberative::PlannerOptions o = setup.planner;
    o.type = t;
    auto planner = deliberative::GlobalPlanner::create(o, map);
    deliberative::PlanRecord r{
        deliberative::to_string(t), planner->plan({start, goal, overlay}), {}, {}};
    r.expanded = planner->last_expanded();
    if (auto* h = dynamic_cast<deliberative::HierarchicalPlanner*>(planner.get()))
      r.reduced_cells = h->last_reduced_cells();
    records.push_back(std::move(r));
  }
  progress.advance(1, "writing");

  nlohmann::json j = deliberative::plan_json(records.front(), setup.robot_min_radius);
  j["map"] = dxf.string();
  j["start"] = {start.x, start.y};
  j["goal"] = {goal.x, goal.y};
  if (args.compare) {
    auto& c = j["compare"] = nlohmann::json::object();
    for (const auto& r : records)
      c[r.planner] = deliberative::plan_json(r, setup.robot_min_radius);
  }
  ensure_writable_directory(out);
  write_all_or_nothing(out, [&](const fs::path& staging) {
    write_atomically(staging / "plan.json", [&](std::ostream& o) { o << j.dump(1) << "\n"; });
    deliberative::save_plan_png(*map, overlay.get(), records, start, goal, staging / "plan.png");
    write_atomically(staging / "config.ini", [&](std::ostream& o) {
      o << "; effective configuration of: hycar plan " << dxf.string() << "\n";
      setup.maps.write(o);
      deliberative::PlannerOptions::schema().write(o, setup.planner);
    });
  });
  progress.finish();

  for (const auto& r : records)
    print_path(r);
  if (args.compare) {
    const auto& h = records.front().path;
    for (const auto& r : records) {
      if (&r.path == &h || !r.path.found || !h.found || r.path.time.total <= 0)
        continue;
      std::printf("%s against %s: time %.1f %% less, length ratio %.3f\n",
                  records.front().planner.c_str(), r.planner.c_str(),
                  100.0 * (1.0 - h.time.total / r.path.time.total), h.length_m / r.path.length_m);
    }
  }
  std::printf("-> %s\n", (out / "plan.json").string().c_str());
  if (!records.front().path.found) {
    std::cerr << "hycar: " << records.front().path.reason << "\n";
    return 3;
  }
  return 0;
}

CLI::App* add_plan_batch_command(CLI::App& app, PlanBatchArgs& args) {
  auto* cmd = app.add_subcommand(
      "plan-batch", "Planning experiment: every planner on every task of a scenario, timed");
  cmd->add_option("scenario", args.scenario, "INI with [planning] tasks")->required();
  cmd->add_option("--repeat", args.repeat, "calls per planner and task (overrides [planning])")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("-o,--out", args.out, "output directory (default results/planning/<scenario>)");
  return cmd;
}

int run_plan_batch(const PlanBatchArgs& args) {
  const auto sc = experiment::PlanningScenario::load(args.scenario);
  const int repeat = args.repeat.value_or(sc.planning.repeat);
  const fs::path out =
      args.out.empty() ? fs::path("results/planning") / sc.name : fs::path(args.out);
  check_directory_creatable(out);
  const std::size_t tasks = sc.planning.goals.size() + sc.planning.pairs.size();
  Progress progress("plan-batch " + sc.name, 4 + tasks);
  auto env = std::make_shared<const maps::Environment>(
      maps::Environment::build(sc.map_path, sc.maps, true, &progress));
  auto map = std::make_shared<const deliberative::PlanningMap>(env);
  const auto results = experiment::run_planning_experiment(sc, map, repeat, &progress);
  experiment::write_planning_report(sc, results, repeat, out);
  progress.finish();
  for (std::size_t i = 0; i < results.tasks.size(); ++i) {
    const auto& r = results.tasks[i];
    std::printf(
        "%2zu %-24s -> %-24s hierarchical %7.3f ms, astar %7.3f ms, mrpt %7.3f ms, "
        "gain %5.1f %%, length ratio %.3f\n",
        i + 1, r.task.from_text.c_str(), r.task.to_text.c_str(), r.hierarchical.median.total,
        r.astar.median.total, r.mrpt.median.total, 100 * r.gain, r.length_ratio);
  }
  std::printf(
      "%s: mean gain %.1f %% (planning phases), %.1f %% (with smoothing); over mrpt "
      "%.1f %%; length ratio mean %.3f, max %.3f -> %s\n",
      sc.name.c_str(), 100 * results.mean_gain, 100 * results.mean_gain_total,
      100 * results.mean_gain_vs_mrpt, results.mean_length_ratio, results.max_length_ratio,
      (out / "REPORT.md").string().c_str());
  return 0;
}

}  // namespace hycar::cli
