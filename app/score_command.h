#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hycar::cli {

// `hycar score-plans`: a manifest of floor plans with their ground truth, each plan converted
// at 5 cm cells and checked against it, one table row per plan.
struct ScorePlansArgs {
  std::string manifest;
  std::string plan_dir;
  std::string out;                // with it, each plan's map outputs in OUT/<stem>/
  std::vector<std::string> only;  // file names of the manifest; empty: all
  std::optional<int> min_pass;    // default: every plan scored
  bool skip_missing = false;
};

// With --skip-missing, the exit status that tells ctest (SKIP_RETURN_CODE) the corpus is absent.
inline constexpr int kScoreSkipped = 77;

CLI::App* add_score_plans_command(CLI::App& app, ScorePlansArgs& args);
// Exit status: 0 when at least --min-pass plans pass, 1 when fewer do, 2 on bad input (the
// manifest, the options), kScoreSkipped with --skip-missing when there is no manifest or plan
// directory.
int run_score_plans(const ScorePlansArgs& args);

}  // namespace hycar::cli
