#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <ostream>
#include <set>
#include <string>

#include "hycar/experiment/experiment_scenario.h"

namespace hycar {
class Progress;
}

namespace hycar::experiment {

struct BatchOutcome {
  int completed = 0;  // run now, successfully
  int skipped = 0;    // finished by an earlier batch
  int failed = 0;
};

// What a batch does beyond its runs' usual records.
struct BatchExtras {
  hycar::Progress* progress = nullptr;  // advanced per run, instead of a bar of the batch's own
  std::set<int> video_runs;             // these runs also write run.mp4 (config.ini unchanged)
};

// One process's share of a batch's runs: shard K of M takes the run indices i with
// i mod M == K - 1 (shard 1/4 of 10 runs: 0, 4, 8).
struct Shard {
  int index = 1;  // K, 1..count
  int count = 1;  // M

  bool has(int run) const { return run % count == index - 1; }
  // "K/M"; anything else, or K outside 1..M, throws InputError naming --shard.
  static Shard parse(const std::string& text);
  std::string name() const;  // "K/M"
};

// What a batch's summary is written from, besides its run directories.
struct BatchSummaryInput {
  std::string scenario_file;  // summary.json's "scenario": the path as hycar batch was given it
  std::string scenario_name;  // REPORT.md's title
  std::uint64_t base_seed = 0;
  int runs = 0;
  double correct_xy = 0.05;           // the threshold localization.png draws
  std::map<int, std::string> failed;  // run index -> why it failed

  static BatchSummaryInput of(const ExperimentScenario& scenario, std::uint64_t base_seed,
                              int runs);
};

// out/run-NNN: run i of a batch.
std::filesystem::path batch_run_dir(const std::filesystem::path& out, int run);

// Every metric of a batch's finished runs, one value per run in run order, leaving out the runs
// listed as failed.
struct BatchValues {
  std::map<std::string, std::vector<double>> values;
  int finished = 0;
};
BatchValues read_batch_values(const std::filesystem::path& out, int runs,
                              const std::map<int, std::string>& failed = {});

// The summary of a batch whose runs are out/run-000 .. run-(runs-1): summary.json and
// summary.csv (mean, sd, min, max and count of every metric over the finished runs, read back in
// run order), and for a navigation batch REPORT.md, the paper's §4, for a localization batch
// REPORT.md, the batch as a row of the paper's Table 1, and with either localization.png, every
// run's position error over the cycles. A run listed in `failed` is reported as failed and not
// read; any other run is counted when its metrics.json is there. hycar batch and hycar merge
// both end with this, so that the same runs give the same bytes.
void write_batch_summary(const BatchSummaryInput& batch, const std::filesystem::path& out);

// `runs` runs of a scenario with seeds base, base+1, ..., `jobs` at a time, each in
// out/run-NNN/. A run whose directory already holds metrics.json is not run again; a failing
// run is reported on `log` and the others go on. A run is recorded in out/.run-NNN.partial and
// renamed into place when complete, so a batch killed at any moment (SIGKILL included) and
// started again runs exactly the runs it had not finished. An OutputError (an unwritable or full
// output directory) stops the batch and is thrown, with no summary written. Ends with
// write_batch_summary.
BatchOutcome run_batch(const ExperimentScenario& scenario, std::uint64_t base_seed, int runs,
                       int jobs, const std::filesystem::path& out, std::ostream& log,
                       const BatchExtras& extras = {});

// The same batch's share `shard`: only its runs, numbered as in the whole batch, and instead of
// the summary, which would cover only part of the batch, its shard record
// out/shard-K-of-M.json (see batch_shards.h), which hycar merge joins with the others'.
BatchOutcome run_batch(const ExperimentScenario& scenario, std::uint64_t base_seed, int runs,
                       int jobs, const Shard& shard, const std::filesystem::path& out,
                       std::ostream& log);

}  // namespace hycar::experiment
