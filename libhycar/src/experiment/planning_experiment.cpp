#include "hycar/experiment/planning_experiment.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "hycar/config/config_file.h"
#include "hycar/config/schema_registry.h"
#include "hycar/core/atomic_file.h"
#include "hycar/core/data_path.h"
#include "hycar/core/input_error.h"
#include "hycar/core/progress.h"
#include "hycar/core/staged_outputs.h"
#include "hycar/core/version.h"
#include "hycar/deliberative/global_planner.h"
#include "hycar/deliberative/place.h"
#include "hycar/deliberative/plan_export.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::experiment {

namespace fs = std::filesystem;
using deliberative::PlannerType;

const config::SectionSchema<PlanningOptions>& PlanningOptions::schema() {
  using O = PlanningOptions;
  static const config::SectionSchema<O> s{
      "planning",
      "Planning experiment (paper §4): tasks every planner plans, each timed",
      {
          {"map", &O::map, "", {}, "DXF blueprint, relative to this file or the shipped data"},
          {"start", &O::start, "", {}, "start of every goal in `goals`: X Y in m or a label"},
          {"goals", &O::goals, "", {}, "destinations planned from `start`: X Y or a label each"},
          {"pairs", &O::pairs, "", {}, "further tasks as FROM -> TO, each side X Y or a label"},
          {"repeat", &O::repeat, "", config::Range::between(1, 100000),
           "calls per planner and task; the medians are reported"},
      }};
  return s;
}

void PlanningScenario::register_sections(config::SchemaRegistry& registry) {
  maps::MapsConfig::register_sections(registry);
  registry.add(deliberative::PlannerOptions::schema()).add(PlanningOptions::schema());
}

PlanningScenario PlanningScenario::load(const fs::path& path) {
  const auto file = config::ConfigFile::load(path);
  config::SchemaRegistry registry;
  register_sections(registry);
  registry.check_sections(file);
  PlanningScenario sc;
  sc.file = path.string();
  sc.name = path.stem().string();
  sc.maps = maps::MapsConfig::load(file);
  sc.planner = deliberative::PlannerOptions::schema().load(file);
  sc.planning = PlanningOptions::schema().load(file);
  if (sc.planning.goals.empty() && sc.planning.pairs.empty())
    file.fail("planning", "goals", "no tasks: give `goals` (with `start`) or `pairs`");
  if (!sc.planning.goals.empty() && sc.planning.start.empty())
    file.fail("planning", "start", "`goals` needs a `start`");
  for (const auto& p : sc.planning.pairs) {
    if (p.find("->") == std::string::npos)
      file.fail("planning", "pairs", "'" + p + "' is not FROM -> TO");
  }
  sc.map_path = resolve_data_path(path.parent_path(), sc.planning.map);
  return sc;
}

std::vector<PlanningTask> PlanningScenario::tasks(const deliberative::PlanningMap& map) const {
  std::vector<PlanningTask> out;
  const auto where = [&](const std::string& key, const std::string& entity) {
    return InputLocation{.file = file, .section = "planning", .key = key, .entity = entity};
  };
  const auto place = [&](const std::string& text, const InputLocation& w, const std::string& what) {
    return deliberative::resolve_place(map, nullptr, text, w, what);
  };
  if (!planning.goals.empty()) {
    const auto start = place(planning.start, where("start", ""), "start");
    for (std::size_t i = 0; i < planning.goals.size(); ++i) {
      const std::string name = "goal " + std::to_string(i + 1);
      out.push_back({planning.start, planning.goals[i], start,
                     place(planning.goals[i], where("goals", name), name)});
    }
  }
  for (std::size_t i = 0; i < planning.pairs.size(); ++i) {
    const std::string& p = planning.pairs[i];
    const auto arrow = p.find("->");
    const auto trim = [](const std::string& t) {
      const auto b = t.find_first_not_of(" \t");
      return b == std::string::npos ? std::string()
                                    : t.substr(b, t.find_last_not_of(" \t") - b + 1);
    };
    const std::string from = trim(p.substr(0, arrow)), to = trim(p.substr(arrow + 2));
    const std::string name = "pair " + std::to_string(i + 1);
    out.push_back({from, to, place(from, where("pairs", name), name + " start"),
                   place(to, where("pairs", name), name + " goal")});
  }
  return out;
}

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

PlannerResult run_planner(deliberative::GlobalPlanner& planner, const PlanningTask& task,
                          int repeat) {
  PlannerResult r;
  std::vector<double> d, g, a, s, t;
  for (int i = 0; i < repeat; ++i) {
    r.path = planner.plan({task.from, task.to, nullptr});
    d.push_back(r.path.time.dijkstra);
    g.push_back(r.path.time.reduced_grid);
    a.push_back(r.path.time.astar);
    s.push_back(r.path.time.smoothing);
    t.push_back(r.path.time.total);
  }
  r.median = {median(d), median(g), median(a), median(s), median(t)};
  return r;
}

double planning_ms(const deliberative::PlanTimes& t) {
  return t.dijkstra + t.reduced_grid + t.astar;
}

}  // namespace

PlanningResults run_planning_experiment(const PlanningScenario& scenario,
                                        std::shared_ptr<const deliberative::PlanningMap> map,
                                        int repeat, Progress* progress) {
  const auto tasks = scenario.tasks(*map);
  std::unique_ptr<deliberative::GlobalPlanner> planners[3];
  const PlannerType types[3] = {PlannerType::Hierarchical, PlannerType::Astar, PlannerType::Mrpt};
  for (int k = 0; k < 3; ++k) {
    deliberative::PlannerOptions o = scenario.planner;
    o.type = types[k];
    planners[k] = deliberative::GlobalPlanner::create(o, map);
  }
  PlanningResults out;
  for (const auto& task : tasks) {
    TaskResult r;
    r.task = task;
    // Each planner's calls back to back: its workspace stays warm, as in the deliberative
    // layer's own thread.
    r.hierarchical = run_planner(*planners[0], task, repeat);
    r.astar = run_planner(*planners[1], task, repeat);
    r.mrpt = run_planner(*planners[2], task, repeat);
    const double h = planning_ms(r.hierarchical.median), a = planning_ms(r.astar.median);
    r.gain = a > 0 ? 1 - h / a : 0;
    r.gain_total =
        r.astar.median.total > 0 ? 1 - r.hierarchical.median.total / r.astar.median.total : 0;
    const double m = planning_ms(r.mrpt.median);
    r.gain_vs_mrpt = m > 0 ? 1 - h / m : 0;
    r.length_ratio = r.astar.path.found && r.astar.path.length_m > 0
                         ? r.hierarchical.path.length_m / r.astar.path.length_m
                         : 0;
    out.tasks.push_back(std::move(r));
    if (progress)
      progress->advance(1, "planning");
  }
  for (const auto& r : out.tasks) {
    out.mean_gain += r.gain / out.tasks.size();
    out.mean_gain_total += r.gain_total / out.tasks.size();
    out.mean_gain_vs_mrpt += r.gain_vs_mrpt / out.tasks.size();
    out.mean_length_ratio += r.length_ratio / out.tasks.size();
    out.max_length_ratio = std::max(out.max_length_ratio, r.length_ratio);
  }
  return out;
}

namespace {

nlohmann::json result_json(const PlannerResult& r) {
  nlohmann::json j = deliberative::plan_json({"", r.path, {}, {}}, 0);
  j.erase("planner");
  j["median_time_ms"] = {{"dijkstra", r.median.dijkstra},
                         {"reduced_grid", r.median.reduced_grid},
                         {"astar", r.median.astar},
                         {"smoothing", r.median.smoothing},
                         {"total", r.median.total}};
  return j;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void write_report_md(std::ostream& o, const PlanningScenario& sc, const PlanningResults& res,
                     int repeat) {
  o << "# Planning experiment: " << sc.name << "\n\n"
    << "Map `" << sc.planning.map << "`, " << res.tasks.size() << " tasks, median of " << repeat
    << " calls per planner and task. Times in ms; *plan* is Dijkstra + reduced grid + A* "
       "(the paper's planning time), *total* adds the shortcutting. Gain = 1 - hierarchical / "
       "astar.\n\n"
    << "| task | from | to | hier. Dijkstra | hier. reduced grid | hier. A* | hier. plan | "
       "hier. total | astar plan | astar total | mrpt plan | hier. cells | astar cells | "
       "hier. m | astar m | mrpt m | gain (plan) | gain (total) | length ratio |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < res.tasks.size(); ++i) {
    const auto& r = res.tasks[i];
    const auto& h = r.hierarchical;
    o << "| " << i + 1 << " | " << r.task.from_text << " | " << r.task.to_text << " | "
      << fmt("%.3f", h.median.dijkstra) << " | " << fmt("%.3f", h.median.reduced_grid) << " | "
      << fmt("%.3f", h.median.astar) << " | " << fmt("%.3f", planning_ms(h.median)) << " | "
      << fmt("%.3f", h.median.total) << " | " << fmt("%.3f", planning_ms(r.astar.median)) << " | "
      << fmt("%.3f", r.astar.median.total) << " | " << fmt("%.3f", planning_ms(r.mrpt.median))
      << " | " << h.path.expanded_cells << " | " << r.astar.path.expanded_cells << " | "
      << fmt("%.3f", h.path.length_m) << " | " << fmt("%.3f", r.astar.path.length_m) << " | "
      << fmt("%.3f", r.mrpt.path.length_m) << " | " << fmt("%.1f %%", 100 * r.gain) << " | "
      << fmt("%.1f %%", 100 * r.gain_total) << " | " << fmt("%.3f", r.length_ratio) << " |\n";
  }
  o << "\nMean gain over A*: **" << fmt("%.1f %%", 100 * res.mean_gain) << "** (plan), "
    << fmt("%.1f %%", 100 * res.mean_gain_total)
    << " (total); over MRPT's PlannerSimple2D: " << fmt("%.1f %%", 100 * res.mean_gain_vs_mrpt)
    << ". Paper: 68.5 %.\n"
    << "Length ratio hierarchical / astar: mean " << fmt("%.3f", res.mean_length_ratio) << ", max "
    << fmt("%.3f", res.max_length_ratio) << ".\n";
}

}  // namespace

void write_planning_report(const PlanningScenario& sc, const PlanningResults& res, int repeat,
                           const fs::path& dir) {
  nlohmann::json j;
  j["scenario"] = sc.file;
  j["map"] = sc.planning.map;
  j["repeat"] = repeat;
  j["mean_gain"] = res.mean_gain;
  j["mean_gain_total"] = res.mean_gain_total;
  j["mean_gain_vs_mrpt"] = res.mean_gain_vs_mrpt;
  j["mean_length_ratio"] = res.mean_length_ratio;
  j["max_length_ratio"] = res.max_length_ratio;
  auto& tasks = j["tasks"] = nlohmann::json::array();
  for (const auto& r : res.tasks) {
    tasks.push_back({{"from", r.task.from_text},
                     {"to", r.task.to_text},
                     {"start", {r.task.from.x, r.task.from.y}},
                     {"goal", {r.task.to.x, r.task.to.y}},
                     {"gain", r.gain},
                     {"gain_total", r.gain_total},
                     {"gain_vs_mrpt", r.gain_vs_mrpt},
                     {"length_ratio", r.length_ratio},
                     {"hierarchical", result_json(r.hierarchical)},
                     {"astar", result_json(r.astar)},
                     {"mrpt", result_json(r.mrpt)}});
  }
  ensure_writable_directory(dir);
  write_all_or_nothing(dir, [&](const fs::path& staging) {
    write_atomically(staging / "summary.json", [&](std::ostream& o) { o << j.dump(1) << "\n"; });
    write_atomically(staging / "REPORT.md",
                     [&](std::ostream& o) { write_report_md(o, sc, res, repeat); });
    write_atomically(staging / "summary.csv", [&](std::ostream& o) {
      o << "task,from,to,planner,found,length_m,expanded_cells,min_clearance_m,dijkstra_ms,"
           "reduced_grid_ms,astar_ms,smoothing_ms,total_ms\n";
      for (std::size_t i = 0; i < res.tasks.size(); ++i) {
        const auto& r = res.tasks[i];
        for (const auto& [name, p] : {std::pair{"hierarchical", &r.hierarchical},
                                      std::pair{"astar", &r.astar}, std::pair{"mrpt", &r.mrpt}}) {
          o << i + 1 << ",\"" << r.task.from_text << "\",\"" << r.task.to_text << "\"," << name
            << "," << p->path.found << "," << p->path.length_m << "," << p->path.expanded_cells
            << "," << p->path.min_clearance_m << "," << p->median.dijkstra << ","
            << p->median.reduced_grid << "," << p->median.astar << "," << p->median.smoothing << ","
            << p->median.total << "\n";
        }
      }
    });
    write_atomically(staging / "config.ini", [&](std::ostream& o) {
      o << "; effective configuration of: hycar plan-batch " << sc.file << "\n";
      sc.maps.write(o);
      deliberative::PlannerOptions::schema().write(o, sc.planner);
      PlanningOptions::schema().write(o, sc.planning);
    });
  });
}

}  // namespace hycar::experiment
