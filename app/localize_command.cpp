#include "localize_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli_support.h"
#include "hycar/config/config_file.h"
#include "hycar/core/atomic_file.h"
#include "hycar/localizer/rawlog_localization.h"

namespace hycar::cli {

namespace fs = std::filesystem;

CLI::App* add_localize_command(CLI::App& app, LocalizeArgs& args) {
  auto* cmd = app.add_subcommand("localize", "Run the localizer on a recorded MRPT rawlog");
  cmd->add_option("--rawlog", args.rawlog, "MRPT rawlog (either format, .gz or not)")->required();
  cmd->add_option("--map", args.map, "known map: .dxf, .gridmap[.gz] or .simplemap[.gz]")
      ->required();
  cmd->add_option("--config", args.config,
                  "INI file with [localizer], [sonar_model], [rawlog] and [grid] sections");
  cmd->add_option("-o,--out", args.out, "output directory (default results/localize/<rawlog>)");
  cmd->add_option("--seed", args.seed, "seed of the particle filter (default 1)");
  cmd->add_option("--beams", args.beams, "laser beams per scan (overrides [rawlog] laser_beams)")
      ->check(CLI::Range(1, localizer::RawlogOptions::kMaxLaserBeams));
  return cmd;
}

namespace {

// The command line that a rerun would take, for the header of config.ini.
std::string command_of(const LocalizeArgs& args, const fs::path& out, std::uint64_t seed) {
  std::string c = "hycar localize --rawlog " + args.rawlog + " --map " + args.map;
  if (!args.config.empty())
    c += " --config " + args.config;
  if (args.beams)
    c += " --beams " + std::to_string(*args.beams);
  return c + " --seed " + std::to_string(seed) + " -o " + out.string();
}

}  // namespace

int run_localize(const LocalizeArgs& args) {
  const config::ConfigFile file =
      args.config.empty() ? config::ConfigFile() : config::ConfigFile::load(args.config);
  const config::SchemaRegistry sections = all_sections();
  sections.check_sections(file);

  localizer::RawlogJob job;
  job.rawlog = args.rawlog;
  job.map = args.map;
  job.maps = maps::MapsConfig::load(file);
  job.localizer = localizer::LocalizerOptions::schema().load(file);
  job.sonar_model = localizer::SonarModelOptions::schema().load(file);
  job.rawlog_options = localizer::RawlogOptions::schema().load(file);
  if (args.beams)
    job.rawlog_options.laser_beams = *args.beams;
  job.seed = args.seed.value_or(1);
  job.out_dir =
      args.out.empty() ? fs::path("results/localize") / job.rawlog.stem() : fs::path(args.out);
  job.command = command_of(args, job.out_dir, job.seed);
  check_directory_creatable(job.out_dir);

  const localizer::RawlogOutcome o = localizer::localize_rawlog(job, std::cerr);
  const double share =
      o.steps > 0 ? 100.0 * static_cast<double>(o.localized_steps) / static_cast<double>(o.steps)
                  : 0.0;
  std::printf("%s: %zu steps, localized in %zu (%.0f %%), ", job.rawlog.string().c_str(), o.steps,
              o.localized_steps, share);
  if (o.first_localized_step >= 0)
    std::printf("first at step %ld, ", o.first_localized_step);
  std::printf("%d relocalizations, %.2f s -> %s\n", o.relocalizations, o.total_s,
              job.out_dir.string().c_str());
  return 0;
}

}  // namespace hycar::cli
