#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hycar/experiment/batch.h"
#include "hycar/experiment/experiment_scenario.h"

namespace hycar::experiment {

// A scenario's effective configuration as a batch's runs write it into config.ini, before any
// run's one_per_run goal is picked.
std::string effective_config(const ExperimentScenario& scenario);

// What `hycar batch --shard K/M` leaves beside its run directories, as shard-K-of-M.json: the
// batch it belongs to (scenario path and name, base seed, run count, the effective
// configuration) and the runs of its share that failed, with their errors. hycar merge needs
// all of that to write the summary the whole batch would have written.
struct ShardRecord {
  BatchSummaryInput batch;  // `failed`: this shard's failed runs only
  Shard shard;
  std::string config;  // effective_config() of the batch's scenario

  static std::string file_name(const Shard& shard);  // shard-K-of-M.json
  // Written atomically into `dir`.
  void write(const std::filesystem::path& dir) const;
  // Throws InputError naming the file when it is not a shard record.
  static ShardRecord read(const std::filesystem::path& file);
};

struct MergeOptions {
  bool allow_gaps = false;  // summarise even if some runs are in no directory
  bool link = false;        // hard-link the runs' files into the output instead of copying
};

struct MergeOutcome {
  BatchSummaryInput batch;   // `failed`: every shard's failed runs
  int shard_records = 0;     // shard-K-of-M.json files read
  int finished = 0;          // runs with metrics.json
  int copied = 0;            // of those, brought into the output (the rest were there already)
  std::vector<int> missing;  // runs in no directory (only with allow_gaps)
};

// `hycar merge`: joins the directories of a batch's shards (each with its run-NNN directories and
// shard-K-of-M.json; shards may share a directory, and `out` may be one of `dirs`) into `out`:
// the runs are copied (or linked) into out/run-NNN, then write_batch_summary writes what one
// `hycar batch` of all the runs would have written, byte for byte. Before anything is written it
// throws InputError, in one line, when a directory holds no shard record; when the records or
// the runs' config.ini and seed files belong to different batches (scenario, its configuration,
// base seed or run count); when two directories hold the same run with different content (all
// files but timing.json are compared); and, unless allow_gaps, when some run is in none.
MergeOutcome merge_shards(const std::vector<std::filesystem::path>& dirs,
                          const std::filesystem::path& out, const MergeOptions& options = {});

}  // namespace hycar::experiment
