#include "hycar/experiment/reproduction.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>

#include "hycar/core/atomic_file.h"
#include "hycar/core/data_path.h"
#include "hycar/core/input_error.h"
#include "hycar/core/parallel_for.h"
#include "hycar/core/progress.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/experiment/batch.h"
#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/navigation_report.h"
#include "hycar/experiment/planning_experiment.h"
#include "hycar/experiment/reproduction_report.h"
#include "hycar/experiment/scenario_run.h"
#include "hycar/experiment/spread.h"
#include "hycar/maps/environment.h"

namespace fs = std::filesystem;

namespace hycar::experiment {

const char* experiment_key(ExperimentKind kind) {
  switch (kind) {
    case ExperimentKind::Table1:
      return "table1";
    case ExperimentKind::Navigation:
      return "navigation";
    case ExperimentKind::Planning:
      return "planning";
  }
  return "?";
}

namespace {

// What --quick cuts: runs per batch, cycles per run, calls per planner. Enough cycles for a
// global localization to start and a navigation run to plan and move.
constexpr int kQuickRuns = 2;
constexpr int kQuickCycles = 120;
constexpr int kQuickRepeat = 1;

const char* const kLocalization[] = {"local",          "global",          "relocalization",
                                     "local-modified", "global-modified", "relocalization-modified",
                                     "global-moving",  "global-1000"};
// The navigation scenarios and what sets their rows apart. The paper's §4: every run reached
// its destination, without a collision; 2.16 cm, 98 %, 0.73 cm and 91 % over the navigation
// runs. The targets are issue 12's: with moving obstacles (moving, and the office's person) no
// collision caused by the robot, and `moving` 99 % success. The arena's batches are its ten
// destinations with ten seeds each; an office run is a whole tour of four rooms, and ten seeds
// of it are the batch. The office is not in the paper, so its rows have no paper figures; its
// robot is 5.6 times the arena's and its grid 5 times coarser, and its position error may be a
// grid cell (5 cm) where the arena's is 1.5 cm.
struct NavigationExperiment {
  const char* name;
  int runs;
  bool in_paper;
  bool moving_obstacles;
  double min_success;
  double max_error_cm;
};
constexpr NavigationExperiment kNavigation[] = {
    {"static", 100, true, false, 1.0, 1.5}, {"modified", 100, true, false, 1.0, 1.5},
    {"moving", 100, true, true, 0.99, 1.5}, {"lost", 100, true, false, 1.0, 1.5},
    {"office", 10, false, true, 1.0, 5.0},
};

const NavigationExperiment& navigation_experiment(const std::string& name) {
  for (const auto& e : kNavigation) {
    if (name == e.name)
      return e;
  }
  throw std::logic_error("reproduction: no navigation experiment " + name);
}
const char* const kPlanning[] = {"trinity", "office"};

ReproductionBatch batch_of(ExperimentKind kind, const std::string& folder, const std::string& name,
                           int runs) {
  return {kind, "config/" + folder + "/" + name + ".ini", runs,
          fs::path(experiment_key(kind)) / name};
}

ExperimentScenario load_for(const ReproductionBatch& b, bool quick) {
  auto sc = ExperimentScenario::load(resolve_data_path({}, b.scenario));
  if (quick)
    sc.sim.run.cycles = std::min(sc.sim.run.cycles, kQuickCycles);
  return sc;
}

// A reproduction directory is either quick or full: their runs must not be mixed.
void check_mode(const fs::path& out, bool quick) {
  const fs::path file = out / "reproduction.json";
  std::ifstream in(file);
  if (in) {
    bool was_quick = false;
    try {
      was_quick = nlohmann::json::parse(in).at("quick").get<bool>();
    } catch (const std::exception& e) {
      throw InputError({file.string(), "", ""}, std::string("unreadable: ") + e.what());
    }
    if (was_quick != quick) {
      throw InputError({out.string(), "", ""},
                       std::string("holds a ") + (was_quick ? "quick" : "full") +
                           " reproduction; give this one another directory (-o)");
    }
    return;
  }
  ensure_writable_directory(out);
  write_atomically(file, [&](std::ostream& o) {
    o << nlohmann::json{{"quick", quick}}.dump(1) << "\n";
  });
}

std::optional<double> mean_of(const std::map<std::string, std::vector<double>>& values,
                              const std::string& key) {
  const auto it = values.find(key);
  if (it == values.end() || it->second.empty())
    return std::nullopt;
  return spread_of(it->second).mean;
}

// Table 1 of the paper: cycles until the correct position is found, cycles with it, 10 runs of
// 2700 cycles.
struct PaperTable1 {
  double found, correct;
};
std::optional<PaperTable1> paper_table1(const std::string& scenario) {
  if (scenario == "local")
    return PaperTable1{0, 2700};
  if (scenario == "global")
    return PaperTable1{674.4, 2025.5};
  if (scenario == "relocalization")
    return PaperTable1{681.8, 2018.2};
  return std::nullopt;
}

void add_table1_rows(ReportSection& s, const std::string& name,
                     const std::map<std::string, std::vector<double>>& v) {
  const auto paper = paper_table1(name);
  const auto converged = mean_of(v, "loc_converged");
  s.rows.push_back({name, "runs converged", "%", std::nullopt, converged, Target::at_least(1)});
  s.rows.push_back({name, "cycles until correct position found", "cycles",
                    paper ? std::optional(paper->found) : std::nullopt,
                    mean_of(v, "loc_found_cycle"),
                    paper ? Target::at_most(paper->found) : Target{}});
  s.rows.push_back({name, "cycles with correct position", "cycles",
                    paper ? std::optional(paper->correct) : std::nullopt,
                    mean_of(v, "loc_correct_cycles"),
                    paper ? Target::at_least(paper->correct) : Target{}});
  s.rows.push_back({name, "position error", "cm", std::nullopt, mean_of(v, "loc_error_xy_cm"), {}});
}

void add_navigation_rows(ReportSection& s, const std::string& name,
                         const std::map<std::string, std::vector<double>>& v) {
  if (!v.count("nav_success"))
    return;
  const NavigationSummary n = summarize_navigation(v);
  const double runs = std::max(1, n.runs);
  const NavigationExperiment& e = navigation_experiment(name);
  const auto paper = [&](double figure) {
    return e.in_paper ? std::optional(figure) : std::nullopt;
  };
  s.rows.push_back(
      {name, "success rate", "%", paper(1.0), n.successes / runs, Target::at_least(e.min_success)});
  if (e.moving_obstacles) {
    s.rows.push_back({name, "collisions caused by the robot", "", paper(0.0),
                      static_cast<double>(n.collisions_by_robot), Target::at_most(0)});
    s.rows.push_back(
        {name, "collisions, all", "", std::nullopt, static_cast<double>(n.collisions), {}});
  } else {
    s.rows.push_back({name, "collisions", "", paper(0.0), static_cast<double>(n.collisions),
                      Target::at_most(0)});
  }
  s.rows.push_back(
      {name, "position error", "cm", paper(2.16), n.error_cm, Target::at_most(e.max_error_cm)});
  s.rows.push_back({name, "certainty", "%", paper(0.98), n.certainty, Target::at_least(0.98)});
  s.rows.push_back({name, "dispersion", "cm", paper(0.73), n.dispersion_cm, {}});
  s.rows.push_back({name, "grouped", "%", paper(0.91), n.grouped, Target::at_least(0.91)});
  s.rows.push_back({name, "time to goal", "s", std::nullopt, n.goal_time_s, {}});
  s.rows.push_back({name, "path / first plan", "", std::nullopt, n.path_ratio, {}});
  s.rows.push_back({name, "re-plans per run", "", std::nullopt, n.replans, {}});
  s.rows.push_back({name, "smallest clearance", "cm", std::nullopt, n.min_clearance_cm, {}});
}

// The planning experiment's gains over plain A*: the paper's 68.5 % on Trinity; the targets are
// issue 10's (80 % on Trinity, 95 % on the office).
void add_planning_rows(ReportSection& s, const std::string& name, const nlohmann::json& summary) {
  const bool trinity = name == "trinity";
  s.rows.push_back({name, "mean planning gain over A*", "%",
                    trinity ? std::optional(0.685) : std::nullopt,
                    summary.at("mean_gain").get<double>(), Target::at_least(trinity ? 0.8 : 0.95)});
  s.rows.push_back({name,
                    "mean gain over MRPT's PlannerSimple2D",
                    "%",
                    std::nullopt,
                    summary.at("mean_gain_vs_mrpt").get<double>(),
                    {}});
  s.rows.push_back({name,
                    "path length, hierarchical / A*, max",
                    "",
                    std::nullopt,
                    summary.at("max_length_ratio").get<double>(),
                    {}});
}

class Reproduction {
 public:
  Reproduction(const ReproductionOptions& options, fs::path out, std::ostream& log)
      : options_(options), out_(std::move(out)), log_(log) {}

  ReproductionOutcome run() {
    check_mode(out_, options_.quick);
    const auto plan = reproduction_plan(options_.quick);
    Report report;
    report.title = "HyCAR: the paper's experiments reproduced";
    report.quick = options_.quick;
    report.sections = {
        {"table1",
         "Table 1: localization",
         "10 runs of 2700 cycles per scenario (the paper's rows: local, global, relocalization; "
         "the others go beyond it). Cycles until found: the first of found_cycles cycles in a "
         "row with the estimate within correct_xy and correct_heading_deg of the truth.",
         {},
         {},
         {}},
        {"navigation",
         "Navigation (§4, Fig. 3)",
         "From the paper's start pose to each of the ten destinations, ten seeds each; office: "
         "a person-sized robot's tour of four rooms across maps/office.dxf, with unmapped boxes "
         "and a person walking, ten seeds (not in the paper; certainty and grouped within "
         "10 cm, two of its grid cells, and a position error target of one, 5 cm). Position "
         "error, certainty, dispersion (weighted RMS distance of the particles to the estimate) "
         "and grouped are means over all cycles of all runs.",
         {},
         {},
         {}},
        {"planning",
         "Planning: hierarchical planner against A*",
         "The same tasks planned by every planner; gain = 1 - hierarchical / A* time over the "
         "planning phases (Dijkstra on the topology, reduced grid, A*).",
         {},
         {},
         {}}};
    for (const ExperimentKind kind :
         {ExperimentKind::Table1, ExperimentKind::Navigation, ExperimentKind::Planning}) {
      std::vector<ReproductionBatch> batches;
      for (const auto& b : plan) {
        if (b.experiment == kind)
          batches.push_back(b);
      }
      ReportSection& section = report.sections[static_cast<std::size_t>(kind)];
      if (kind == ExperimentKind::Planning)
        run_planning(batches, section);
      else
        run_simulated(batches, section);
      outcome_.batches += static_cast<int>(batches.size());
    }
    write_report(report, out_);
    for (const auto& s : report.sections) {
      for (const auto& r : s.rows) {
        if (const auto pass = r.pass()) {
          ++outcome_.rows;
          ++(*pass ? outcome_.passed : outcome_.failed);
        }
      }
    }
    return outcome_;
  }

 private:
  // Table 1 or navigation: the batches' runs under one progress bar, then one run of each again
  // with its video.
  void run_simulated(const std::vector<ReproductionBatch>& batches, ReportSection& section) {
    std::size_t total = 0;
    std::vector<ExperimentScenario> scenarios;
    for (const auto& b : batches) {
      scenarios.push_back(load_for(b, options_.quick));
      total += static_cast<std::size_t>(b.runs);
    }
    Progress progress(section.key, total);
    for (std::size_t i = 0; i < batches.size(); ++i) {
      const auto& b = batches[i];
      progress.advance(0, b.name());
      const auto& sc = scenarios[i];
      BatchExtras extras{&progress, {}};
      if (options_.videos)
        extras.video_runs.insert(0);
      const auto done = run_batch(sc, static_cast<std::uint64_t>(sc.sim.run.seed), b.runs,
                                  options_.jobs, out_ / b.dir, log_, extras);
      outcome_.failed_runs += done.failed;
      const auto read = read_batch_values(out_ / b.dir, b.runs);
      if (section.key == "table1")
        add_table1_rows(section, b.name(), read.values);
      else
        add_navigation_rows(section, b.name(), read.values);
      section.links.push_back({b.name() + ": batch report", b.dir / "REPORT.md"});
      section.links.push_back({b.name() + ": runs", b.dir});
      section.figures.push_back(section.key == "table1" ? b.dir / "localization.png"
                                                        : b.dir / "run-000" / "figure.png");
    }
    if (options_.videos) {
      std::vector<fs::path> videos(batches.size());
      hycar::parallel_for(static_cast<int>(batches.size()), options_.jobs, [&](int i) {
        const auto k = static_cast<std::size_t>(i);
        videos[k] = video_of_first_run(scenarios[k], batches[k].dir);
      });
      for (std::size_t i = 0; i < batches.size(); ++i)
        section.links.push_back({batches[i].name() + ": video of run 0", videos[i]});
    }
    progress.finish();
  }

  // Run 0 records its video as it runs. When it was run without (by hycar batch, from the job
  // list), it is run again beside the batch: the same seed gives the same run.
  fs::path video_of_first_run(const ExperimentScenario& sc, const fs::path& batch) {
    const fs::path own = batch_run_dir(batch, 0) / "run.mp4";
    std::error_code ec;
    if (fs::exists(out_ / own, ec))
      return own;
    const fs::path again = batch / "video";
    if (!fs::exists(out_ / again / "run.mp4", ec))
      run_scenario(sc.for_run(0), static_cast<std::uint64_t>(sc.sim.run.seed), out_ / again,
                   nullptr, {.video = simrob3d::VideoMode::TopDown});
    return again / "run.mp4";
  }

  void run_planning(const std::vector<ReproductionBatch>& batches, ReportSection& section) {
    Progress progress("planning", batches.size());
    for (const auto& b : batches) {
      progress.advance(0, b.name());
      const fs::path dir = out_ / b.dir;
      std::error_code ec;
      if (!fs::exists(dir / "summary.json", ec)) {
        const auto sc = PlanningScenario::load(resolve_data_path({}, b.scenario));
        auto env = std::make_shared<const maps::Environment>(
            maps::Environment::build(sc.map_path, sc.maps, true, nullptr));
        auto map = std::make_shared<const deliberative::PlanningMap>(env);
        write_planning_report(sc, run_planning_experiment(sc, map, b.runs), b.runs, dir);
      }
      std::ifstream in(dir / "summary.json");
      add_planning_rows(section, b.name(), nlohmann::json::parse(in));
      section.links.push_back({b.name() + ": planning report", b.dir / "REPORT.md"});
      progress.advance(1);
    }
    progress.finish();
  }

  ReproductionOptions options_;
  fs::path out_;
  std::ostream& log_;
  ReproductionOutcome outcome_;
};

}  // namespace

std::vector<ReproductionBatch> reproduction_plan(bool quick) {
  std::vector<ReproductionBatch> plan;
  for (const char* s : kLocalization)
    plan.push_back(batch_of(ExperimentKind::Table1, "localization", s, quick ? kQuickRuns : 10));
  for (const NavigationExperiment& e : kNavigation)
    plan.push_back(
        batch_of(ExperimentKind::Navigation, "navigation", e.name, quick ? kQuickRuns : e.runs));
  for (const char* s : kPlanning) {
    auto b = batch_of(ExperimentKind::Planning, "planning", s, 0);
    b.runs = quick ? kQuickRepeat
                   : PlanningScenario::load(resolve_data_path({}, b.scenario)).planning.repeat;
    plan.push_back(b);
  }
  return plan;
}

std::vector<std::string> reproduction_jobs(const ReproductionOptions& options,
                                           const fs::path& out) {
  if (options.quick)
    throw InputError({"--quick", "", ""},
                     "a quick reproduction's runs are cut short, which hycar batch cannot do; "
                     "list the full reproduction's jobs");
  std::vector<std::string> jobs;
  for (const auto& b : reproduction_plan(false)) {
    const std::string dir = (out / b.dir).generic_string();
    if (b.experiment == ExperimentKind::Planning) {
      jobs.push_back("hycar plan-batch " + b.scenario + " --repeat " + std::to_string(b.runs) +
                     " -o " + dir);
    } else {
      jobs.push_back("hycar batch " + b.scenario + " --runs " + std::to_string(b.runs) +
                     " --jobs " + std::to_string(options.jobs) + " -o " + dir);
    }
  }
  return jobs;
}

ReproductionOutcome reproduce(const ReproductionOptions& options, const fs::path& out,
                              std::ostream& log) {
  return Reproduction(options, out, log).run();
}

}  // namespace hycar::experiment
