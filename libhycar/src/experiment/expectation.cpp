#include "hycar/experiment/expectation.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "hycar/experiment/batch.h"

namespace hycar::experiment {
namespace {

using config::Range;

constexpr const char* kSection = "expect";

std::string format_bound(const MetricBound& b) {
  return b.metric + (b.bound == Bound::AtLeast ? " >= " : " <= ") +
         config::detail::format_double(b.value);
}

MetricBound parse_bound(const config::ConfigFile& file, const std::string& text) {
  std::istringstream in(text);
  MetricBound b;
  std::string op, rest;
  if (!(in >> b.metric >> op >> b.value) || (in >> rest) || (op != ">=" && op != "<=") ||
      !std::isfinite(b.value)) {
    file.fail(kSection, "metrics", "'" + text + "' is not 'METRIC >= VALUE' or 'METRIC <= VALUE'");
  }
  b.bound = op == ">=" ? Bound::AtLeast : Bound::AtMost;
  return b;
}

bool has_section(const config::ConfigFile& file) {
  for (const auto& s : file.sections()) {
    if (s == kSection)
      return true;
  }
  return false;
}

}  // namespace

const config::SectionSchema<ExpectOptions>& ExpectOptions::schema() {
  static const config::SectionSchema<ExpectOptions> s{
      kSection,
      "The outcome each run must reach, and the share of a batch's runs that must reach it",
      {{"metrics",
        &ExpectOptions::metrics,
        "",
        {},
        "bounds on the run's metrics.json, 'METRIC >= VALUE' or 'METRIC <= VALUE' each; a run "
        "meets the outcome when it has every metric and each is within its bound"},
       {"min_success_share", &ExpectOptions::min_success_share, "", Range::between(0, 1),
        "the share of a batch's runs that must meet it (hycar batch exits 1 otherwise)"}}};
  return s;
}

std::optional<Expectation> Expectation::load(const config::ConfigFile& file) {
  if (!has_section(file))
    return std::nullopt;
  const ExpectOptions o = ExpectOptions::schema().load(file);
  if (o.metrics.empty())
    file.fail(kSection, "metrics", "give at least one bound");
  Expectation e;
  for (const auto& text : o.metrics)
    e.bounds.push_back(parse_bound(file, text));
  e.min_success_share = o.min_success_share;
  return e;
}

void Expectation::write(std::ostream& out) const {
  ExpectOptions o;
  for (const auto& b : bounds)
    o.metrics.push_back(format_bound(b));
  o.min_success_share = min_success_share;
  ExpectOptions::schema().write(out, o);
}

std::vector<std::string> Expectation::missed(const std::map<std::string, double>& metrics) const {
  std::vector<std::string> out;
  for (const auto& b : bounds) {
    const auto it = metrics.find(b.metric);
    if (it == metrics.end()) {
      out.push_back(format_bound(b) + " (no such metric)");
      continue;
    }
    const bool ok = b.bound == Bound::AtLeast ? it->second >= b.value : it->second <= b.value;
    if (!ok)
      out.push_back(format_bound(b) + " (got " + config::detail::format_double(it->second) + ")");
  }
  return out;
}

void ExpectationObserver::add_metrics(std::map<std::string, double>& metrics) const {
  metrics["expect_met"] = expectation_.missed(metrics).empty() ? 1.0 : 0.0;
}

ExpectationVerdict judge_batch(const Expectation& expectation, const std::filesystem::path& out,
                               int runs) {
  ExpectationVerdict v;
  v.runs = runs;
  // Rounded up: 0.9 of 10 runs is 9, 0.9 of 11 is 10.
  v.needed = static_cast<int>(std::ceil(expectation.min_success_share * runs - 1e-9));
  for (int i = 0; i < runs; ++i) {
    std::ifstream in(batch_run_dir(out, i) / "metrics.json");
    if (!in) {
      v.missed[i] = {"no metrics.json: the run did not finish"};
      continue;
    }
    const auto metrics =
        nlohmann::json::parse(in).at("metrics").get<std::map<std::string, double>>();
    auto missed = expectation.missed(metrics);
    if (missed.empty())
      ++v.met;
    else
      v.missed[i] = std::move(missed);
  }
  v.pass = v.met >= v.needed;
  return v;
}

void print_verdict(std::ostream& out, const ExpectationVerdict& v) {
  out << "expect: " << v.met << " of " << v.runs << " runs met [expect] (needed " << v.needed
      << "): " << (v.pass ? "pass" : "fail") << "\n";
  for (const auto& [run, missed] : v.missed) {
    out << "  run " << run << " missed:";
    for (const auto& m : missed)
      out << " " << m << ";";
    out << "\n";
  }
}

}  // namespace hycar::experiment
