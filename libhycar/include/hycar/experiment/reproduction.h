#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace hycar::experiment {

enum class ExperimentKind { Table1, Navigation, Planning };

// "table1", "navigation", "planning": report.json's keys and the output's subdirectories.
const char* experiment_key(ExperimentKind kind);

// One batch of the paper's experiments: a scenario, how many runs (a planning experiment's
// calls per planner and task), and where it goes under the reproduction's directory.
struct ReproductionBatch {
  ExperimentKind experiment = ExperimentKind::Table1;
  std::string scenario;  // shipped path, e.g. config/localization/local.ini
  int runs = 10;
  std::filesystem::path dir;  // relative to the reproduction's directory
  std::string name() const { return dir.filename().string(); }
};

struct ReproductionOptions {
  // Fewer runs and cycles through the same code: a check that everything runs, whose figures
  // are not comparable with the paper's.
  bool quick = false;
  int jobs = 2;
  // One run of each localization and navigation scenario again with run.mp4, for the report.
  bool videos = true;
};

// The batches `hycar reproduce` runs, in order: Table 1 (every scenario of
// config/localization/, 10 runs each), the navigation scenarios (100 runs each: the ten
// destinations with ten seeds), and the planning experiment on both maps.
std::vector<ReproductionBatch> reproduction_plan(bool quick);

// The same batches as shell commands, one per line, so that another scheduler (GNU parallel, a
// Slurm array) runs them; `hycar reproduce` with the same directory afterwards finds the runs
// done and writes the report.
std::vector<std::string> reproduction_jobs(const ReproductionOptions& options,
                                           const std::filesystem::path& out);

struct ReproductionOutcome {
  int batches = 0;
  int failed_runs = 0;
  int rows = 0, passed = 0, failed = 0;  // report rows with a target, and how they went
};

// Runs what is not done yet (finished runs are kept, so an interrupted reproduction resumes),
// then writes out/REPORT.md, out/report.html and out/report.json. A directory that holds a
// reproduction of the other kind (quick or not) is refused: its runs would be mixed in.
ReproductionOutcome reproduce(const ReproductionOptions& options, const std::filesystem::path& out,
                              std::ostream& log);

}  // namespace hycar::experiment
