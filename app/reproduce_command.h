#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace hycar::cli {

// `hycar reproduce`: Table 1, the navigation experiments and the planning experiment, with
// REPORT.md, report.html and report.json.
struct ReproduceArgs {
  std::string out = "results/reproduction";
  int jobs = 2;
  bool quick = false;
  bool no_videos = false;
  bool print_jobs = false;
};

CLI::App* add_reproduce_command(CLI::App& app, ReproduceArgs& args);
int run_reproduce(const ReproduceArgs& args);

}  // namespace hycar::cli
