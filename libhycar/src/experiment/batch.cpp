#include "hycar/experiment/batch.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>

#include "hycar/core/atomic_file.h"
#include "hycar/core/progress.h"
#include "hycar/experiment/localization_plot.h"
#include "hycar/experiment/localization_report.h"
#include "hycar/experiment/navigation_report.h"
#include "hycar/experiment/scenario_run.h"
#include "hycar/experiment/spread.h"

namespace hycar::experiment {
namespace fs = std::filesystem;

namespace {

fs::path run_dir(const fs::path& out, int i) {
  char name[32];
  std::snprintf(name, sizeof name, "run-%03d", i);
  return out / name;
}

}  // namespace

BatchOutcome run_batch(const ExperimentScenario& scenario, std::uint64_t base_seed, int runs,
                       int jobs, const fs::path& out, std::ostream& log) {
  hycar::ensure_writable_directory(out);
  BatchOutcome outcome;
  std::vector<std::string> errors(static_cast<std::size_t>(runs));
  std::mutex mutex;
  hycar::Progress progress("batch " + scenario.sim.name, static_cast<std::size_t>(runs));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < runs; i = next++) {
      const fs::path dir = run_dir(out, i);
      std::error_code ec;
      if (fs::exists(dir / "metrics.json", ec)) {
        std::lock_guard lock(mutex);
        ++outcome.skipped;
        progress.advance();
        continue;
      }
      std::string error;
      try {
        run_scenario(scenario.for_run(i), base_seed + static_cast<std::uint64_t>(i), dir);
      } catch (const std::exception& e) {
        error = e.what();
      }
      std::lock_guard lock(mutex);
      if (error.empty()) {
        ++outcome.completed;
      } else {
        ++outcome.failed;
        errors[static_cast<std::size_t>(i)] = error;
        log << "run " << i << " (seed " << base_seed + static_cast<std::uint64_t>(i)
            << ") failed: " << error << "\n";
      }
      progress.advance();
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, std::min(jobs, runs)); ++j)
    pool.emplace_back(worker);
  for (auto& t : pool)
    t.join();
  progress.finish();

  // The summary reads every finished run back, in run order, so it does not depend on which
  // worker finished first.
  std::map<std::string, std::vector<double>> values;
  nlohmann::json failed = nlohmann::json::array();
  int finished = 0;
  for (int i = 0; i < runs; ++i) {
    if (!errors[static_cast<std::size_t>(i)].empty()) {
      failed.push_back({{"run", i}, {"error", errors[static_cast<std::size_t>(i)]}});
      continue;
    }
    std::ifstream in(run_dir(out, i) / "metrics.json");
    if (!in)
      continue;
    const auto j = nlohmann::json::parse(in);
    for (const auto& [key, v] : j.at("metrics").items())
      values[key].push_back(v.get<double>());
    ++finished;
  }
  nlohmann::json summary;
  summary["scenario"] = scenario.sim.file;
  summary["base_seed"] = base_seed;
  summary["runs"] = runs;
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
      o << navigation_report(scenario.sim.name, summarize_navigation(values));
    });
  } else if (values.count("loc_converged")) {
    hycar::write_atomically(out / "REPORT.md", [&](std::ostream& o) {
      o << localization_report(scenario.sim.name, values, finished);
    });
  }
  if (values.count("loc_converged")) {
    std::vector<std::vector<double>> tracks;
    for (int i = 0; i < runs; ++i) {
      if (errors[static_cast<std::size_t>(i)].empty())
        tracks.push_back(read_position_errors(run_dir(out, i) / "cycles.csv"));
    }
    draw_localization_errors(out / "localization.png", tracks, scenario.localizer.correct_xy);
  }
  return outcome;
}

}  // namespace hycar::experiment
