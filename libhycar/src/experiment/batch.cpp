#include "hycar/experiment/batch.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <vector>

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"
#include "hycar/core/output_error.h"
#include "hycar/core/parallel_for.h"
#include "hycar/core/progress.h"
#include "hycar/experiment/batch_shards.h"
#include "hycar/experiment/localization_plot.h"
#include "hycar/experiment/localization_report.h"
#include "hycar/experiment/navigation_report.h"
#include "hycar/experiment/scenario_run.h"
#include "hycar/experiment/spread.h"

namespace hycar::experiment {
namespace fs = std::filesystem;

Shard Shard::parse(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return InputError({.key = "--shard"}, "'" + text + "' " + why);
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    throw bad("is not K/M (shard K of M, e.g. 1/4)");
  const auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 6 ||
        !std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw bad("is not K/M (shard K of M, e.g. 1/4)");
    return std::stoi(part);
  };
  Shard s;
  s.index = number(text.substr(0, slash));
  s.count = number(text.substr(slash + 1));
  if (s.count < 1)
    throw bad("has no shards: M must be at least 1");
  if (s.index < 1 || s.index > s.count)
    throw bad("is out of range: K must be 1.." + std::to_string(s.count));
  return s;
}

std::string Shard::name() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

BatchSummaryInput BatchSummaryInput::of(const ExperimentScenario& scenario, std::uint64_t base_seed,
                                        int runs) {
  BatchSummaryInput b;
  b.scenario_file = scenario.sim.file;
  b.scenario_name = scenario.sim.name;
  b.base_seed = base_seed;
  b.runs = runs;
  b.correct_xy = scenario.localizer.correct_xy;
  return b;
}

fs::path batch_run_dir(const fs::path& out, int i) {
  char name[32];
  std::snprintf(name, sizeof name, "run-%03d", i);
  return out / name;
}

namespace {

// Where run i is recorded while it runs: beside its directory, under a name no finished run has.
fs::path partial_run_dir(const fs::path& out, int i) {
  fs::path dir = batch_run_dir(out, i);
  return dir.replace_filename("." + dir.filename().string() + ".partial");
}

// Renames a finished run's directory into place. rename(2) is atomic, so run-NNN either does not
// exist or holds the whole run, whenever the batch is killed; what an unfinished run left there
// (by a batch of an older version, which wrote run-NNN directly) goes first.
void publish_run(const fs::path& partial, const fs::path& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::rename(partial, dir, ec);
  if (ec)
    throw OutputError({.file = dir.string()}, "cannot write output: " + ec.message());
}

// Runs the listed run indices of a batch, `jobs` at a time; failures go into `failed`. A run
// whose directory holds metrics.json is finished and skipped; any other is run from scratch, in
// out/.run-NNN.partial, which replaces whatever a killed batch left there. An OutputError (a
// full disk, say) stops the batch: no run can be recorded, and it is thrown once the runs under
// way have ended.
BatchOutcome run_runs(const ExperimentScenario& scenario, std::uint64_t base_seed,
                      const std::vector<int>& indices, int jobs, const fs::path& out,
                      std::ostream& log, std::map<int, std::string>& failed,
                      const std::string& label, const BatchExtras& extras) {
  hycar::ensure_writable_directory(out);
  BatchOutcome outcome;
  std::mutex mutex;
  std::atomic<bool> stopped{false};
  std::exception_ptr output_error;
  const int count = static_cast<int>(indices.size());
  std::optional<hycar::Progress> own;
  hycar::Progress& progress =
      extras.progress ? *extras.progress : own.emplace(label, static_cast<std::size_t>(count));
  // Each run catches its own failure: one run's exception must not stop the batch.
  hycar::parallel_for(count, jobs, [&](int k) {
    const int i = indices[static_cast<std::size_t>(k)];
    const fs::path dir = batch_run_dir(out, i);
    std::error_code ec;
    if (fs::exists(dir / "metrics.json", ec)) {
      std::lock_guard lock(mutex);
      ++outcome.skipped;
      progress.advance();
      return;
    }
    if (stopped)
      return;
    const fs::path partial = partial_run_dir(out, i);
    fs::remove_all(partial, ec);
    std::string error;
    try {
      run_scenario(scenario.for_run(i), base_seed + static_cast<std::uint64_t>(i), partial, nullptr,
                   {.video = extras.video_runs.count(i) > 0 ? simrob3d::VideoMode::TopDown
                                                            : simrob3d::VideoMode::Off});
      publish_run(partial, dir);
    } catch (const OutputError&) {
      fs::remove_all(partial, ec);
      std::lock_guard lock(mutex);
      if (!stopped.exchange(true))
        output_error = std::current_exception();
      return;
    } catch (const std::exception& e) {
      error = e.what();
    }
    fs::remove_all(partial, ec);
    std::lock_guard lock(mutex);
    if (error.empty()) {
      ++outcome.completed;
    } else {
      ++outcome.failed;
      failed[i] = error;
      log << "run " << i << " (seed " << base_seed + static_cast<std::uint64_t>(i)
          << ") failed: " << error << "\n";
    }
    progress.advance();
  });
  if (own)
    own->finish();
  if (output_error)
    std::rethrow_exception(output_error);
  return outcome;
}

}  // namespace

BatchValues read_batch_values(const fs::path& out, int runs,
                              const std::map<int, std::string>& failed) {
  BatchValues read;
  for (int i = 0; i < runs; ++i) {
    if (failed.count(i))
      continue;
    const fs::path file = batch_run_dir(out, i) / "metrics.json";
    std::ifstream in(file);
    const int err = errno;
    std::error_code ec;
    if (!in && fs::exists(file, ec)) {
      // A finished run left out would change the summary without a word.
      throw OutputError({.file = file.string()},
                        std::string("cannot read a finished run: ") + std::strerror(err));
    }
    if (!in)
      continue;
    const auto j = nlohmann::json::parse(in);
    for (const auto& [key, v] : j.at("metrics").items())
      read.values[key].push_back(v.get<double>());
    ++read.finished;
  }
  return read;
}

void write_batch_summary(const BatchSummaryInput& batch, const fs::path& out) {
  // The summary reads every finished run back, in run order, so it does not depend on which
  // worker, or which shard, finished first.
  // Named, not a structured binding: the lambdas below capture them, which clang 14 refuses.
  const BatchValues read = read_batch_values(out, batch.runs, batch.failed);
  const auto& values = read.values;
  const int finished = read.finished;
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& [run, error] : batch.failed)
    failed.push_back({{"run", run}, {"error", error}});
  nlohmann::json summary;
  summary["scenario"] = batch.scenario_file;
  summary["base_seed"] = batch.base_seed;
  summary["runs"] = batch.runs;
  summary["finished"] = finished;
  summary["failed"] = failed;
  std::string csv = "metric,mean,sd,min,max,n\n";
  for (const auto& [key, v] : values) {
    const auto m = spread_of(v);
    summary["metrics"][key] = {
        {"mean", m.mean}, {"sd", m.sd}, {"min", m.min}, {"max", m.max}, {"n", m.n}};
    char line[256];
    std::snprintf(line, sizeof line, "%s,%.9g,%.9g,%.9g,%.9g,%zu\n", key.c_str(), m.mean, m.sd,
                  m.min, m.max, m.n);
    csv += line;
  }
  hycar::write_atomically(out / "summary.json",
                          [&](std::ostream& o) { o << summary.dump(1) << "\n"; });
  hycar::write_atomically(out / "summary.csv", [&](std::ostream& o) { o << csv; });
  // A navigation batch is reported as the paper's §4 does, a localization batch as a row of
  // Table 1; both draw their localizers' errors.
  if (values.count("nav_success")) {
    hycar::write_atomically(out / "REPORT.md", [&](std::ostream& o) {
      o << navigation_report(batch.scenario_name, summarize_navigation(values));
    });
  } else if (values.count("loc_converged")) {
    hycar::write_atomically(out / "REPORT.md", [&](std::ostream& o) {
      o << localization_report(batch.scenario_name, values, finished);
    });
  }
  if (values.count("loc_converged")) {
    std::vector<std::vector<double>> tracks;
    for (int i = 0; i < batch.runs; ++i) {
      if (!batch.failed.count(i))
        tracks.push_back(read_position_errors(batch_run_dir(out, i) / "cycles.csv"));
    }
    draw_localization_errors(out / "localization.png", tracks, batch.correct_xy);
  }
}

BatchOutcome run_batch(const ExperimentScenario& scenario, std::uint64_t base_seed, int runs,
                       int jobs, const fs::path& out, std::ostream& log,
                       const BatchExtras& extras) {
  std::vector<int> all(static_cast<std::size_t>(runs));
  for (int i = 0; i < runs; ++i)
    all[static_cast<std::size_t>(i)] = i;
  auto batch = BatchSummaryInput::of(scenario, base_seed, runs);
  const auto outcome = run_runs(scenario, base_seed, all, jobs, out, log, batch.failed,
                                "batch " + scenario.sim.name, extras);
  write_batch_summary(batch, out);
  return outcome;
}

BatchOutcome run_batch(const ExperimentScenario& scenario, std::uint64_t base_seed, int runs,
                       int jobs, const Shard& shard, const fs::path& out, std::ostream& log) {
  std::vector<int> mine;
  for (int i = 0; i < runs; ++i) {
    if (shard.has(i))
      mine.push_back(i);
  }
  ShardRecord record;
  record.batch = BatchSummaryInput::of(scenario, base_seed, runs);
  record.shard = shard;
  record.config = effective_config(scenario);
  const auto outcome = run_runs(scenario, base_seed, mine, jobs, out, log, record.batch.failed,
                                "batch " + scenario.sim.name + " shard " + shard.name(), {});
  record.write(out);
  return outcome;
}

}  // namespace hycar::experiment
