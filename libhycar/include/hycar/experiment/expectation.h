#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/config/section_schema.h"
#include "simrob3d/cycle_observer.h"

namespace hycar::experiment {

// [expect]: the outcome each run of a scenario must reach, and the share of a batch's runs that
// must reach it (the fault scenarios of config/faults/).
struct ExpectOptions {
  std::vector<std::string> metrics = {};  // "METRIC >= VALUE" or "METRIC <= VALUE" each
  double min_success_share = 1.0;
  static const config::SectionSchema<ExpectOptions>& schema();
};

enum class Bound { AtLeast, AtMost };

struct MetricBound {
  std::string metric;
  Bound bound = Bound::AtLeast;
  double value = 0;
};

// The outcome, parsed once when the scenario is loaded.
struct Expectation {
  std::vector<MetricBound> bounds;
  double min_success_share = 1.0;

  // The [expect] section of `file`, if it has one; InputError naming the key for a bound that is
  // not "METRIC >= VALUE" or "METRIC <= VALUE".
  static std::optional<Expectation> load(const config::ConfigFile& file);
  void write(std::ostream& out) const;

  // The bounds one run's metrics miss, as "METRIC >= VALUE (got X)" or "METRIC >= VALUE (no
  // such metric)"; none when the run reached the outcome.
  std::vector<std::string> missed(const std::map<std::string, double>& metrics) const;
};

// A batch of `runs` runs against its expectation, from the metrics.json of each finished run
// in out/run-NNN: how many met it, how many had to, and per run that missed, what it missed.
struct ExpectationVerdict {
  int met = 0;
  int runs = 0;
  int needed = 0;
  bool pass = false;
  std::map<int, std::vector<std::string>> missed;  // run index -> missed bounds
};
ExpectationVerdict judge_batch(const Expectation& expectation, const std::filesystem::path& out,
                               int runs);
// "expect: 9 of 10 runs met [expect] (needed 9): pass", then a line per run that missed.
void print_verdict(std::ostream& out, const ExpectationVerdict& verdict);

// Adds expect_met (1 or 0) to a run's metrics. It must be the run's last observer with metrics:
// it reads what the simulator and the observers before it added.
class ExpectationObserver final : public simrob3d::CycleObserver {
 public:
  explicit ExpectationObserver(Expectation expectation) : expectation_(std::move(expectation)) {}

  std::string csv_header() const override { return ""; }
  void observe(const simrob3d::CycleRecord&, std::string&) override {}
  void add_metrics(std::map<std::string, double>& metrics) const override;
  void write_files(const std::filesystem::path&) const override {}
  std::vector<mrpt::math::TPose2D> figure_dots() const override { return {}; }
  std::string figure_label() const override { return ""; }

 private:
  Expectation expectation_;
};

}  // namespace hycar::experiment
