#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.h"
#include "hycar/controller/derived_defaults.h"
#include "hycar/core/atomic_file.h"
#include "hycar/core/progress.h"
#include "hycar/experiment/batch.h"
#include "hycar/experiment/batch_shards.h"
#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"
#include "hycar/functional/sequencer.h"
#include "hycar/maps/drawing_views.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/map_outputs.h"
#include "live_view.h"
#include "localize_command.h"
#include "plan_command.h"
#include "reproduce_command.h"
#include "score_command.h"

namespace fs = std::filesystem;
using namespace hycar;

namespace {

// `hycar maps`: the environment-map layer end to end, blueprint to the three views.
int run_maps(const std::string& dxf_arg, const std::string& out_arg, const cli::MapOptions& mo,
             bool explain) {
  const fs::path dxf = cli::shipped_file(dxf_arg);
  const fs::path out = out_arg.empty() ? fs::path("results/maps") / dxf.stem() : fs::path(out_arg);
  const maps::MapsConfig config = cli::load_checked_maps_config(mo);
  check_directory_creatable(out);

  Progress progress("maps", 5);
  maps::Environment env = maps::Environment::build(dxf, config, true, &progress,
                                                   cli::explain_on_failure(config, explain));
  progress.advance(1, "writing");
  // write_map_outputs makes the directory, and takes it away again if the outputs fail.
  const fs::path prefix = out / dxf.stem();
  const auto files = maps::write_map_outputs(
      env, prefix, {.extra = [&](const fs::path& dir) {
        write_atomically(dir / "config.ini", [&](std::ostream& o) {
          o << "; effective configuration of: hycar maps " << dxf.string() << "\n";
          cli::effective_config(config, env).write(o);
        });
      }});
  progress.finish();

  for (const auto& w : env.drawing.warnings)
    std::cerr << "warning: " << dxf.string() << ": " << w << "\n";
  cli::print_inferences(env, config, explain);
  std::cout << dxf.string() << ": " << env.summary() << "\n";
  for (const auto& r : env.topology->regions()) {
    std::printf("  region %3d  %-22s %8.3f m2  %8zu cells\n", r.id, r.label.c_str(), r.area,
                r.cell_count);
  }
  std::cout << "wrote " << files.size() << " files to " << out.string() << " (see "
            << (prefix.string() + ".topo.png") << ")\n";
  return 0;
}

// `hycar maps --views`: the separate drawings of a file, as [dxf] view numbers them.
int list_drawing_views(const std::string& dxf_arg, const cli::MapOptions& mo) {
  const fs::path dxf = cli::shipped_file(dxf_arg);
  maps::MapsConfig config = cli::load_checked_maps_config(mo);
  config.dxf.view = 0;
  const auto views = maps::find_views(maps::read_dxf(dxf, config.dxf, false));
  std::cout << dxf.string() << ": " << views.size() << " separate drawings\n";
  for (std::size_t k = 0; k < views.size(); ++k) {
    std::printf("  view %zu  %s, %.0f m of walls\n", k + 1, views[k].describe().c_str(),
                views[k].wall_length);
  }
  return 0;
}

// `hycar run`: one run of a scenario, recorded in its run directory.
// With `run_index`, it is run N of `hycar batch`: seed base + N, and a one_per_run mission's
// goal N mod the goal count, so that one run of a batch can be repeated alone.
int run_scenario(const std::string& file, std::optional<std::uint64_t> seed,
                 std::optional<int> run_index, const std::string& out_arg,
                 const experiment::ExtraOutputs& extra) {
  const auto experiment_scenario =
      experiment::ExperimentScenario::load(file).for_run(run_index.value_or(0));
  const simrob3d::Scenario& scenario = experiment_scenario.sim;
  const std::uint64_t s = seed.value_or(static_cast<std::uint64_t>(scenario.run.seed)) +
                          static_cast<std::uint64_t>(run_index.value_or(0));
  const fs::path out = out_arg.empty()
                           ? fs::path("results") / scenario.name / ("seed-" + std::to_string(s))
                           : fs::path(out_arg);
  check_directory_creatable(out);
  Progress progress("run " + scenario.name, static_cast<std::size_t>(scenario.run.cycles));
  const auto metrics = experiment::run_scenario(experiment_scenario, s, out, &progress, extra);
  progress.finish();
  std::printf(
      "%s seed %llu: %.0f cycles, %.2f m driven, %.0f collisions, odometry drift %.3f m -> %s\n",
      scenario.name.c_str(), static_cast<unsigned long long>(s), metrics.at("cycles"),
      metrics.at("distance_m"), metrics.at("collisions"), metrics.at("odometry_final_error_m"),
      out.string().c_str());
  return 0;
}

// `hycar batch`: many seeds in parallel, with a summary; with a shard, only that share of the
// runs, and the shard record hycar merge joins.
int run_batch(const std::string& file, std::optional<std::uint64_t> seed, int runs, int jobs,
              const std::string& shard_arg, const std::string& out_arg) {
  const std::optional<experiment::Shard> shard =
      shard_arg.empty() ? std::nullopt : std::optional(experiment::Shard::parse(shard_arg));
  const auto experiment_scenario = experiment::ExperimentScenario::load(file);
  const simrob3d::Scenario& scenario = experiment_scenario.sim;
  const std::uint64_t base = seed.value_or(static_cast<std::uint64_t>(scenario.run.seed));
  const fs::path out = out_arg.empty() ? fs::path("results") / scenario.name : fs::path(out_arg);
  check_directory_creatable(out);
  if (!shard) {
    const auto outcome =
        experiment::run_batch(experiment_scenario, base, runs, jobs, out, std::cerr);
    std::printf("%s: %d runs done, %d already finished, %d failed -> %s\n", scenario.name.c_str(),
                outcome.completed, outcome.skipped, outcome.failed,
                (out / "summary.csv").string().c_str());
    bool expected = true;
    if (experiment_scenario.expect) {
      const auto verdict = experiment::judge_batch(*experiment_scenario.expect, out, runs);
      experiment::print_verdict(std::cout, verdict);
      expected = verdict.pass;
    }
    return outcome.failed > 0 || !expected ? 1 : 0;
  }
  const auto outcome =
      experiment::run_batch(experiment_scenario, base, runs, jobs, *shard, out, std::cerr);
  std::printf(
      "%s shard %s: %d runs done, %d already finished, %d failed -> %s (hycar merge joins the "
      "shards)\n",
      scenario.name.c_str(), shard->name().c_str(), outcome.completed, outcome.skipped,
      outcome.failed, (out / experiment::ShardRecord::file_name(*shard)).string().c_str());
  return outcome.failed > 0 ? 1 : 0;
}

// `hycar merge`: a batch's shards joined, with the summary the whole batch would have written.
int run_merge(const std::vector<std::string>& dir_args, const std::string& out_arg, bool allow_gaps,
              bool link) {
  std::vector<fs::path> dirs(dir_args.begin(), dir_args.end());
  const fs::path out(out_arg);
  check_directory_creatable(out);
  const auto m = experiment::merge_shards(dirs, out, {.allow_gaps = allow_gaps, .link = link});
  std::printf("%s: %d of %d runs from %d shard records (%d brought in), %zu failed",
              m.batch.scenario_name.c_str(), m.finished, m.batch.runs, m.shard_records, m.copied,
              m.batch.failed.size());
  if (!m.missing.empty())
    std::printf(", %zu missing", m.missing.size());
  std::printf(" -> %s\n", (out / "summary.csv").string().c_str());
  return m.batch.failed.empty() ? 0 : 1;
}

}  // namespace

namespace {

// The symbols of the derived defaults, and each formula with its reason.
void write_derived_defaults(std::ostream& out) {
  out << "## Defaults derived from the robot\n\n"
         "A key marked *derived* below follows, unless the configuration sets it, from the "
         "robot's footprint (R, its circumradius; L, its length), its top speed vmax and cruise "
         "v = vmax / 2, its max_acceleration a, the cycle time dt, the longest max_range of its "
         "range sensors rho, and the grid's cell c. A run's config.ini lists the values derived, "
         "with the formulas, above its sections; the paper's robot (8 x 6 cm, 0.2 m/s, 1 m/s^2, "
         "0.1 s, 1 m sonars, 1 cm cells) gets the values it was tuned with.\n\n"
         "| key | formula | why |\n|---|---|---|\n";
  for (const auto& d : controller::derived_defaults())
    out << "| [" << d.section << "] `" << d.key << "` | " << d.formula << " | " << d.why << " |\n";
  out << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "HyCAR: hybrid control architecture for autonomous robots, with the SimRob3D "
      "simulator.",
      "hycar"};
  app.require_subcommand(0, 1);
  bool no_table_cache = false;
  app.add_flag("--no-table-cache", no_table_cache,
               "build expected-range tables afresh: [localizer] table_cache = user keeps none "
               "(sets HYCAR_TABLE_CACHE=off)");

  auto* maps_cmd = app.add_subcommand(
      "maps", "Convert a DXF blueprint into grid and topological maps, with pictures");
  std::string dxf = "maps/trinity.dxf", out;
  cli::MapOptions map_options;
  maps_cmd->add_option("dxf", dxf, "DXF blueprint")->capture_default_str();
  maps_cmd->add_option("-o,--out", out, "output directory (default results/maps/<name>)");
  cli::add_map_options(*maps_cmd, map_options);
  bool explain = false, list_views = false;
  cli::add_explain_flag(*maps_cmd, explain);
  maps_cmd->add_flag("--views", list_views,
                     "list the separate drawings (floors, views) the file holds, largest first, "
                     "with their extents, and convert nothing");

  auto* run_cmd = app.add_subcommand("run", "Run a scenario once and record it");
  std::string scenario_file, run_out;
  std::optional<std::uint64_t> seed;
  run_cmd->add_option("scenario", scenario_file, "scenario INI")->required();
  run_cmd->add_option("--seed", seed, "seed (default: the scenario's [run] seed)");
  std::optional<int> run_index;
  run_cmd
      ->add_option("--run", run_index,
                   "repeat run N of hycar batch: seed + N, and goal N of a one_per_run mission")
      ->check(CLI::Range(0, 100000));
  run_cmd->add_option("-o,--out", run_out, "run directory (default results/<scenario>/seed-N)");
  experiment::ExtraOutputs extra;
  run_cmd->add_flag("--rawlog", extra.rawlog,
                    "also write run.rawlog (MRPT rawlog) and run_groundtruth.txt");
  bool video = false, video_3d = false, view = false, paused = false;
  auto* view_flag = run_cmd->add_flag(
      "--view", view,
      "watch the run in a live 3-D window: camera, pause, step, speed, and "
      "obstacles dragged with Shift and the left button (written into config.ini)");
  auto* paused_flag =
      run_cmd->add_flag("--paused", paused, "with --view: open the window with the run paused");
  auto* video_flag = run_cmd->add_flag("--video", video,
                                       "also write run.mp4, top-down (as [run] video = true does)");
  run_cmd
      ->add_flag("--video-3d", video_3d,
                 "also write run.mp4, the 3-D scene from a chase and a fixed camera (as [run] "
                 "video = 3d does)")
      ->excludes(video_flag);
  paused_flag->needs(view_flag);

  auto* view_cmd =
      app.add_subcommand("view", "Replay a finished run in the live window, from its files");
  std::string view_dir;
  std::optional<double> view_at;
  view_cmd->add_option("run_dir", view_dir, "run directory (with config.ini and cycles.csv)")
      ->required();
  view_cmd->add_option("--at", view_at, "open paused at this simulated time (s)")
      ->check(CLI::NonNegativeNumber);

  auto* batch_cmd = app.add_subcommand("batch", "Run a scenario with many seeds in parallel");
  int runs = 10, jobs = 2;
  batch_cmd->add_option("scenario", scenario_file, "scenario INI")->required();
  batch_cmd->add_option("--runs", runs, "number of runs")->check(CLI::Range(1, 100000));
  batch_cmd->add_option("--jobs", jobs, "runs at a time")->check(CLI::Range(1, 256));
  batch_cmd->add_option("--seed", seed, "base seed (default: the scenario's [run] seed)");
  batch_cmd->add_option("-o,--out", run_out, "output directory (default results/<scenario>)");
  std::string shard;
  batch_cmd->add_option(
      "--shard", shard,
      "K/M: run only shard K of M, the run indices i with i mod M == K-1 (run-NNN keeps the "
      "batch's numbering), and write OUT/shard-K-of-M.json instead of the summary; hycar merge "
      "joins the shards");

  auto* merge_cmd = app.add_subcommand(
      "merge",
      "Join the shards of a batch (hycar batch --shard K/M) and write the summary, REPORT.md and "
      "figures one hycar batch of all the runs would have written");
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  bool allow_gaps = false, link = false;
  merge_cmd->add_option("dirs", merge_dirs, "the shards' output directories (they may share one)")
      ->required();
  merge_cmd->add_option("-o,--out", merge_out, "output directory (may be one of the DIRs)")
      ->required();
  merge_cmd->add_flag("--allow-gaps", allow_gaps,
                      "summarise even when some runs are in none of the directories");
  merge_cmd->add_flag("--link", link,
                      "hard-link the runs' files into the output instead of copying them");

  auto* config_cmd = app.add_subcommand("config",
                                        "Print the configuration reference or the "
                                        "effective configuration");
  bool reference = false;
  std::string config_file;
  config_cmd->add_flag("--reference", reference, "every section and key, as Markdown");
  bool sequencer_dot = false;
  config_cmd->add_flag("--sequencer-dot", sequencer_dot,
                       "the functional layer's sequencer automaton, as Graphviz dot");
  config_cmd->add_option("--config", config_file,
                         "INI file to check and print with defaults filled in (a scenario as its "
                         "run's config.ini, derived values with their formulas)");

  cli::LocalizeArgs localize_args;
  auto* localize_cmd = cli::add_localize_command(app, localize_args);
  cli::PlanArgs plan_args;
  auto* plan_cmd = cli::add_plan_command(app, plan_args);
  cli::PlanBatchArgs plan_batch_args;
  auto* plan_batch_cmd = cli::add_plan_batch_command(app, plan_batch_args);
  cli::ReproduceArgs reproduce_args;
  auto* reproduce_cmd = cli::add_reproduce_command(app, reproduce_args);
  cli::ScorePlansArgs score_args;
  auto* score_cmd = cli::add_score_plans_command(app, score_args);

  return cli::run(argc, argv, app, [&]() -> int {
    if (no_table_cache)
      ::setenv("HYCAR_TABLE_CACHE", "off", 1);
    if (*localize_cmd)
      return cli::run_localize(localize_args);
    if (*plan_cmd)
      return cli::run_plan(plan_args);
    if (*plan_batch_cmd)
      return cli::run_plan_batch(plan_batch_args);
    if (*reproduce_cmd)
      return cli::run_reproduce(reproduce_args);
    if (*score_cmd)
      return cli::run_score_plans(score_args);
    if (*config_cmd) {
      if (reference) {
        write_derived_defaults(std::cout);
        cli::all_sections().write_reference(std::cout, [](const auto& section, const auto& key) {
          const auto* d = controller::derived_default(section, key);
          return d ? std::string(d->formula) : std::string();
        });
        return 0;
      }
      if (sequencer_dot) {
        functional::Sequencer::write_dot(std::cout);
        return 0;
      }
      cli::write_effective_config(config_file, std::cout);
      return 0;
    }
    if (*run_cmd) {
      extra.video = video_3d ? simrob3d::VideoMode::ThreeD
                    : video  ? simrob3d::VideoMode::TopDown
                             : simrob3d::VideoMode::Off;
      if (!view)
        return run_scenario(scenario_file, seed, run_index, run_out, extra);
      int status = 0;
      cli::run_in_window("hycar run " + scenario_file, paused,
                         [&](const simrob3d::FrameSinkFactory& live) {
                           extra.live = live;
                           status = run_scenario(scenario_file, seed, run_index, run_out, extra);
                         });
      return status;
    }
    if (*view_cmd) {
      cli::view_run(view_dir, view_at);
      return 0;
    }
    if (*batch_cmd)
      return run_batch(scenario_file, seed, runs, jobs, shard, run_out);
    if (*merge_cmd)
      return run_merge(merge_dirs, merge_out, allow_gaps, link);
    // With no subcommand the main job runs on the shipped arena.
    if (list_views)
      return list_drawing_views(dxf, map_options);
    return run_maps(dxf, out, map_options, explain);
  });
}
