#include "hycar/localizer/rawlog_localization.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "hycar/core/atomic_file.h"
#include "hycar/core/progress.h"
#include "hycar/core/staged_outputs.h"
#include "hycar/localizer/expected_range_table.h"
#include "hycar/localizer/localizer.h"
#include "hycar/localizer/rawlog_map.h"
#include "hycar/localizer/rawlog_reader.h"
#include "hycar/localizer/ray_cast_oracle.h"
#include "hycar/localizer/table_cache.h"

namespace hycar::localizer {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct OracleInfo {
  std::string type;  // ray_cast | table
  double aperture = 0, max_range = 0;
  // What it holds when the report is written: a table fills its tiles as the run goes.
  std::shared_ptr<const RangeOracle> oracle;
  int stride = 1;
};

// Ray casting for beams when the options say so, tables for cones (and for beams otherwise),
// the tables sharing the memory cap as the Localizer's own factory shares it.
ObservationModel::OracleFactory oracle_factory(const RawlogJob& job, const maps::GridMap& grid,
                                               const std::vector<RangeSensorMount>& mounts,
                                               std::vector<OracleInfo>& built) {
  const bool ray_cast = job.rawlog_options.laser_oracle == LaserOracle::RayCast;
  int tables = 0;
  for (std::size_t i = 0; i < mounts.size(); ++i) {
    const RangeSensorMount& m = mounts[i];
    if (ray_cast && m.aperture == 0)
      continue;
    bool seen = false;
    for (std::size_t j = 0; j < i && !seen; ++j) {
      seen = same_kind(mounts[j], m);
    }
    tables += seen ? 0 : 1;
  }
  const auto cap = static_cast<std::size_t>(job.localizer.table_max_memory_mib * 1048576.0 /
                                            std::max(tables, 1));
  const int headings = job.localizer.table_headings;
  const std::filesystem::path cache = table_cache_directory(job.localizer);
  return [&grid, &built, ray_cast, cap, headings, cache](
             double aperture, double, double max_range) -> std::shared_ptr<const RangeOracle> {
    if (ray_cast && aperture == 0) {
      auto oracle = std::make_shared<const RayCastOracle>(grid, max_range);
      built.push_back({"ray_cast", aperture, max_range, oracle, 1});
      return oracle;
    }
    auto table = ExpectedRangeTable::shared(grid, aperture, max_range, headings, cap, cache);
    built.push_back({"table", aperture, max_range, table, table->stride()});
    return table;
  };
}

struct StepRecord {
  double time = 0;
  PoseEstimate estimate;
  double match = 0;
  bool localized = false;
  int particles = 0;
  std::size_t filtered = 0;
};

std::string tum_line(double t, const mrpt::math::TPose2D& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", t, p.x, p.y,
                std::sin(p.phi / 2), std::cos(p.phi / 2));
  return buf;
}

std::string csv_of(const std::vector<StepRecord>& records) {
  std::ostringstream csv;
  csv << "step,time,est_x,est_y,est_theta,certainty,dispersion_xy,dispersion_theta,grouped,match,"
         "localized,particles,filtered\n";
  char buf[320];
  for (std::size_t i = 0; i < records.size(); ++i) {
    const StepRecord& r = records[i];
    const PoseEstimate& e = r.estimate;
    std::snprintf(buf, sizeof buf, "%zu,%.6f,%.6f,%.6f,%.6f,%.4f,%.6f,%.6f,%.4f,%.4f,%d,%d,%zu\n",
                  i, r.time, e.pose.x, e.pose.y, e.pose.phi, e.certainty, e.dispersion_xy,
                  e.dispersion_theta, e.grouped, r.match, r.localized ? 1 : 0, r.particles,
                  r.filtered);
    csv << buf;
  }
  return csv.str();
}

}  // namespace

RawlogOutcome localize_rawlog(const RawlogJob& job, std::ostream& warnings) {
  // Bad options fail before the rawlog and the map are read.
  job.localizer.validate();
  job.sonar_model.validate();
  const auto start = Clock::now();
  const RecordedRun run = read_rawlog(job.rawlog, job.rawlog_options);
  const double read_s = since(start);

  auto stage = Clock::now();
  const RawlogMap map = load_rawlog_map(job.map, job.maps, job.rawlog_options);
  const double map_s = since(stage);

  stage = Clock::now();
  std::vector<OracleInfo> oracles;
  Localizer localizer(job.localizer, job.sonar_model, map.grid, run.mounts, job.seed,
                      oracle_factory(job, map.grid, run.mounts, oracles));
  const double setup_s = since(stage);

  stage = Clock::now();
  RawlogOutcome outcome;
  std::vector<StepRecord> records;
  records.reserve(run.steps.size());
  std::string tum;
  std::size_t readings = 0;
  bool matched = false;
  const std::size_t check_at = std::min(
      run.steps.size(), static_cast<std::size_t>(job.rawlog_options.no_match_warning_steps));
  {
    Progress progress("localize " + job.rawlog.stem().string(), run.steps.size());
    for (std::size_t i = 0; i < run.steps.size(); ++i) {
      const RawlogStep& step = run.steps[i];
      const LocalizerState& s = localizer.update(step.odometry, step.readings);
      records.push_back(
          {step.time, s.estimate, s.match, s.localized, s.particles, s.filtered.size()});
      tum += tum_line(step.time, s.estimate.pose);
      readings += step.readings.size();
      matched = matched || s.match > 0 || s.localized;
      if (s.localized) {
        ++outcome.localized_steps;
        if (outcome.first_localized_step < 0)
          outcome.first_localized_step = static_cast<long>(i);
      }
      if (i + 1 == check_at && !matched) {
        outcome.map_mismatch = true;
        warnings << "warning: " << job.rawlog.string() << ": no reading matched the map "
                 << job.map.string() << " in the first " << check_at
                 << " steps; is it this run's map, in the same frame? Going on.\n";
      }
      progress.advance();
    }
    progress.finish();
  }
  const double localize_s = since(stage);
  outcome.steps = run.steps.size();
  outcome.relocalizations = localizer.state().relocalizations;
  outcome.total_s = since(start);

  nlohmann::json j;
  j["rawlog"] = job.rawlog.string();
  j["rawlog_format"] = run.format;
  j["map"] = job.map.string();
  j["map_format"] = map.format;
  j["seed"] = job.seed;
  j["entries"] = run.entries;
  j["odometry_entries"] = run.odometry_entries;
  j["steps"] = outcome.steps;
  j["readings_per_step"] =
      outcome.steps > 0 ? static_cast<double>(readings) / static_cast<double>(outcome.steps) : 0.0;
  j["invalid_beams"] = run.invalid_beams;
  nlohmann::json sensors = nlohmann::json::array();
  for (const RawlogSensor& s : run.sensors)
    sensors.push_back({{"label", s.label}, {"kind", s.kind}, {"mounts", s.mounts}});
  j["sensors"] = sensors;
  j["grid"] = {{"width", map.grid.width()},           {"height", map.grid.height()},
               {"resolution", map.grid.resolution()}, {"x_min", map.grid.x_min()},
               {"y_min", map.grid.y_min()},           {"free_cells", map.grid.free_cell_count()}};
  nlohmann::json oracle_list = nlohmann::json::array();
  for (const OracleInfo& o : oracles) {
    oracle_list.push_back({{"type", o.type},
                           {"aperture", o.aperture},
                           {"max_range", o.max_range},
                           {"bytes", o.oracle->bytes()},
                           {"stride", o.stride}});
  }
  j["oracles"] = oracle_list;
  j["localized_steps"] = outcome.localized_steps;
  j["localized_share"] = outcome.steps > 0 ? static_cast<double>(outcome.localized_steps) /
                                                 static_cast<double>(outcome.steps)
                                           : 0.0;
  j["first_localized_step"] = outcome.first_localized_step;
  j["relocalizations"] = outcome.relocalizations;
  j["map_mismatch_warning"] = outcome.map_mismatch;
  if (!records.empty()) {
    const auto& last = records.back().estimate.pose;
    j["final_estimate"] = {{"x", last.x}, {"y", last.y}, {"theta", last.phi}};
  }
  j["runtime_s"] = {{"read_rawlog", read_s},
                    {"load_map", map_s},
                    {"setup", setup_s},
                    {"localize", localize_s},
                    {"total", outcome.total_s}};
  j["steps_per_second"] = localize_s > 0 ? static_cast<double>(outcome.steps) / localize_s : 0.0;

  ensure_writable_directory(job.out_dir);
  write_all_or_nothing(job.out_dir, [&](const fs::path& dir) {
    write_atomically(dir / "trajectory_est.tum", [&](std::ostream& o) { o << tum; });
    write_atomically(dir / "steps.csv", [&](std::ostream& o) { o << csv_of(records); });
    write_atomically(dir / "config.ini", [&](std::ostream& o) {
      o << "; effective configuration of: " << job.command << "\n";
      job.maps.write(o);
      o << "\n";
      LocalizerOptions::schema().write(o, job.localizer);
      o << "\n";
      SonarModelOptions::schema().write(o, job.sonar_model);
      o << "\n";
      RawlogOptions::schema().write(o, job.rawlog_options);
    });
    // Last, so that a directory with summary.json holds a finished run.
    write_atomically(dir / "summary.json", [&](std::ostream& o) { o << j.dump(1) << "\n"; });
  });
  return outcome;
}

}  // namespace hycar::localizer
