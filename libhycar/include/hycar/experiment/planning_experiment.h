#pragma once

#include <mrpt/math/TPoint2D.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hycar/config/section_schema.h"
#include "hycar/deliberative/path.h"
#include "hycar/deliberative/planner_options.h"
#include "hycar/maps/maps_config.h"

namespace hycar {
class Progress;
}
namespace hycar::deliberative {
class PlanningMap;
}

namespace hycar::experiment {

// [planning]: the paper's planning experiment (§4): the same start-goal pairs planned by every
// planner, each timed over `repeat` calls.
struct PlanningOptions {
  std::string map = "maps/trinity.dxf";
  std::string start = "";               // with `goals`: every goal is planned from here
  std::vector<std::string> goals = {};  // "X Y" or a region label each
  std::vector<std::string> pairs = {};  // "FROM -> TO", each side "X Y" or a label
  int repeat = 20;
  static const config::SectionSchema<PlanningOptions>& schema();
};

struct PlanningTask {
  std::string from_text, to_text;
  mrpt::math::TPoint2D from, to;
};

// A planning experiment as one INI file: the maps, [planner] options and [planning] tasks.
struct PlanningScenario {
  std::string file;
  std::string name;  // the file's stem
  maps::MapsConfig maps;
  deliberative::PlannerOptions planner;
  PlanningOptions planning;
  std::filesystem::path map_path;

  // Throws InputError naming the file, section and key for anything wrong.
  static PlanningScenario load(const std::filesystem::path& path);
  static void register_sections(config::SchemaRegistry& registry);
  // The tasks with their places resolved (and checked) on the map.
  std::vector<PlanningTask> tasks(const deliberative::PlanningMap& map) const;
};

// One planner on one task: the path of its last call, and per phase the median over the calls.
struct PlannerResult {
  deliberative::Path path;
  deliberative::PlanTimes median;
};

struct TaskResult {
  PlanningTask task;
  PlannerResult hierarchical, astar, mrpt;
  // 1 - hierarchical / astar over the planning phases (Dijkstra, reduced grid, A*), and over the
  // whole call (smoothing included).
  double gain = 0, gain_total = 0;
  double gain_vs_mrpt = 0;
  double length_ratio = 0;  // hierarchical / astar, both after shortcutting
};

struct PlanningResults {
  std::vector<TaskResult> tasks;
  double mean_gain = 0, mean_gain_total = 0, mean_gain_vs_mrpt = 0;
  double max_length_ratio = 0, mean_length_ratio = 0;
};

PlanningResults run_planning_experiment(const PlanningScenario& scenario,
                                        std::shared_ptr<const deliberative::PlanningMap> map,
                                        int repeat, Progress* progress = nullptr);

// REPORT.md (the table), summary.csv (a row per task), summary.json and config.ini, all or none.
void write_planning_report(const PlanningScenario& scenario, const PlanningResults& results,
                           int repeat, const std::filesystem::path& dir);

}  // namespace hycar::experiment
