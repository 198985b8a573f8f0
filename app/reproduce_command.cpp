#include "reproduce_command.h"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "hycar/core/atomic_file.h"
#include "hycar/experiment/reproduction.h"

namespace hycar::cli {

CLI::App* add_reproduce_command(CLI::App& app, ReproduceArgs& args) {
  auto* cmd = app.add_subcommand(
      "reproduce",
      "Run the paper's experiments (Table 1, navigation, planning) and write a report with the "
      "paper's figures beside ours; an interrupted reproduction resumes");
  cmd->add_option("-o,--out", args.out, "output directory")->capture_default_str();
  cmd->add_option("--jobs", args.jobs, "runs at a time")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_flag("--quick", args.quick,
                "fewer runs and cycles through the same code (under a minute); not comparable "
                "with the paper");
  cmd->add_flag("--no-videos", args.no_videos, "skip the one run per scenario with run.mp4");
  cmd->add_flag("--print-jobs", args.print_jobs,
                "print the batches as commands, one per line, for GNU parallel or a Slurm "
                "array; then hycar reproduce -o with the same directory writes the report");
  return cmd;
}

int run_reproduce(const ReproduceArgs& args) {
  experiment::ReproductionOptions options;
  options.quick = args.quick;
  options.jobs = args.jobs;
  options.videos = !args.no_videos;
  if (args.print_jobs) {
    for (const auto& line : experiment::reproduction_jobs(options, args.out))
      std::cout << line << "\n";
    return 0;
  }
  check_directory_creatable(args.out);
  const auto start = std::chrono::steady_clock::now();
  const auto outcome = experiment::reproduce(options, args.out, std::cerr);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "reproduction: %d batches, %d failed runs; %d of %d targets met, %d missed; %.0f s "
      "-> %s/REPORT.md\n",
      outcome.batches, outcome.failed_runs, outcome.passed, outcome.rows, outcome.failed, seconds,
      args.out.c_str());
  return outcome.failed_runs > 0 ? 1 : 0;
}

}  // namespace hycar::cli
