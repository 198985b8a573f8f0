#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hycar::experiment {

// What a figure must reach: at least or at most a value, or nothing (shown for comparison).
struct Target {
  enum class Kind { None, AtLeast, AtMost };
  Kind kind = Kind::None;
  double value = 0;
  static Target at_least(double v) { return {Kind::AtLeast, v}; }
  static Target at_most(double v) { return {Kind::AtMost, v}; }
  // Whether `measured` meets it; nothing when there is no target or nothing was measured.
  std::optional<bool> met_by(std::optional<double> measured) const;
};

// One line of the report: the paper's figure, ours, the target.
struct ReportRow {
  std::string scenario;
  std::string figure;  // "success rate", "cycles until found", ...
  std::string unit;    // "%", "cm", "cycles", "" ...; a "%" figure is kept as a fraction
  std::optional<double> paper;
  std::optional<double> measured;
  Target target;
  std::optional<bool> pass() const { return target.met_by(measured); }
};

// A link from the report to a file of the reproduction, relative to its directory.
struct ReportLink {
  std::string label;
  std::filesystem::path path;
};

struct ReportSection {
  std::string key;    // table1, navigation, planning
  std::string title;  // for the reader
  std::string note;   // how the figures are defined
  std::vector<ReportRow> rows;
  std::vector<ReportLink> links;
  std::vector<std::filesystem::path> figures;  // PNGs shown in report.html
};

struct Report {
  std::string title;
  bool quick = false;
  std::vector<ReportSection> sections;
};

// REPORT.md, report.html (self-contained: the figures are embedded) and report.json (for each
// experiment and row: paper, measured, target and pass), written under `dir` all or none.
void write_report(const Report& report, const std::filesystem::path& dir);

}  // namespace hycar::experiment
