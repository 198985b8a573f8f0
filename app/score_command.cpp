#include "score_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"
#include "hycar/core/progress.h"
#include "hycar/experiment/floorplan_manifest.h"
#include "hycar/experiment/floorplan_score.h"

namespace hycar::cli {

namespace fs = std::filesystem;
using experiment::FloorplanEntry;
using experiment::FloorplanScore;
using experiment::FloorplanVerdict;

CLI::App* add_score_plans_command(CLI::App& app, ScorePlansArgs& args) {
  auto* cmd = app.add_subcommand(
      "score-plans",
      "Convert each floor plan of a manifest at 5 cm cells and check it against its ground "
      "truth: extent, free area, regions, connected share, paths for a 0.15 m robot");
  cmd->add_option("manifest", args.manifest,
                  "JSON list of plans: file, verdict, check (see the README)")
      ->required();
  cmd->add_option("plan_dir", args.plan_dir, "directory holding the plans' files")->required();
  cmd->add_option("-o,--out", args.out, "write each plan's map outputs into OUT/<plan>/");
  cmd->add_option("--only", args.only, "score only these plans (file names, comma-separated)")
      ->delimiter(',');
  cmd->add_option("--min-pass", args.min_pass,
                  "exit 0 when at least N plans pass (default: all of those scored)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--skip-missing", args.skip_missing,
                "exit 77 (skipped) when the manifest or the plan directory does not exist");
  return cmd;
}

namespace {

constexpr std::size_t kFileWidth = 40;

bool continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (char c : s)
    n += continuation(c) ? 0 : 1;
  return n;
}

// Long names keep their start and their end, which is where plans of one source differ
// ("CityScope+CS_Proxymix__...HIGH-SCHOOL_ALLFL.dxf"); cut between UTF-8 characters only.
std::string shortened(const std::string& name) {
  if (display_width(name) <= kFileWidth)
    return name;
  std::size_t head = 20;
  while (head > 0 && continuation(name[head]))
    --head;
  std::size_t tail = name.size() - (kFileWidth - 3 - 20);
  while (tail < name.size() && continuation(name[tail]))
    ++tail;
  return name.substr(0, head) + "..." + name.substr(tail);
}

std::string padded(const std::string& s, std::size_t width) {
  const std::size_t w = display_width(s);
  return w >= width ? s : s + std::string(width - w, ' ');
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts)
    out += (out.empty() ? "" : "; ") + p;
  return out;
}

// What the last column says: why a plan was refused or failed, nothing for a plan that passed
// on its checks.
std::string notes(const FloorplanEntry& e, const FloorplanScore& s) {
  if (s.refused)
    return (s.pass ? "refused cleanly: " : "refused: ") + s.error;
  if (!s.converted)
    return s.error;
  if (s.failed.empty())
    return {};
  if (e.verdict == FloorplanVerdict::Unreasonable)
    return "wrong map, not refused: " + joined(s.failed);
  return joined(s.failed);
}

void print_header() {
  std::printf("%-4s %s %-19s %14s %8s %7s %6s %5s %6s  %s\n", "",
              padded("plan", kFileWidth).c_str(), "verdict", "extent m", "free m2", "regions",
              "joined", "paths", "s", "notes");
}

void print_row(const FloorplanEntry& e, const FloorplanScore& s) {
  const auto& m = s.measured;
  std::printf("%-4s %s %-19s ", s.pass ? "PASS" : "FAIL",
              padded(shortened(e.file), kFileWidth).c_str(), experiment::to_string(e.verdict));
  if (s.converted) {
    std::printf("%6.1f x %5.1f %8.0f %7zu %6.2f %2d/%-2d", m.extent_x, m.extent_y, m.free_area,
                m.regions, m.connected_share, m.paths_ok, m.paths_total);
  } else {
    std::printf("%14s %8s %7s %6s  -/%-2zu", "-", "-", "-", "-", e.check.paths.size());
  }
  std::printf(" %6.1f  %s\n", s.seconds, notes(e, s).c_str());
  std::fflush(stdout);
}

// The entries --only names, in the manifest's order; a name the manifest does not hold is
// refused rather than scored as nothing.
std::vector<FloorplanEntry> selected(std::vector<FloorplanEntry> all, const ScorePlansArgs& args) {
  if (args.only.empty())
    return all;
  std::set<std::string> wanted(args.only.begin(), args.only.end());
  std::vector<FloorplanEntry> kept;
  for (auto& e : all) {
    if (wanted.erase(e.file))
      kept.push_back(std::move(e));
  }
  if (!wanted.empty()) {
    throw InputError({.entity = "--only"}, "no plan '" + *wanted.begin() + "' in " + args.manifest);
  }
  return kept;
}

// The progress bar shares the terminal with the table: it is wiped before each row, and the
// next advance draws it again below.
void clear_progress_line() {
  if (Progress::enabled_for_stderr())
    std::fputs("\r\033[K", stderr);
}

}  // namespace

int run_score_plans(const ScorePlansArgs& args) {
  std::error_code ec;
  if (args.skip_missing) {
    for (const fs::path p : {args.manifest, args.plan_dir}) {
      if (!fs::exists(p, ec)) {
        std::printf("score-plans: %s does not exist: skipped\n", p.string().c_str());
        return kScoreSkipped;
      }
    }
  }
  const auto entries = selected(experiment::load_floorplan_manifest(args.manifest), args);
  if (!fs::is_directory(args.plan_dir, ec))
    throw InputError({.file = args.plan_dir}, "is not a directory of plans");
  const std::size_t min_pass =
      args.min_pass ? static_cast<std::size_t>(*args.min_pass) : entries.size();
  if (min_pass > entries.size()) {
    throw InputError({.entity = "--min-pass"}, std::to_string(min_pass) + " is more than the " +
                                                   std::to_string(entries.size()) +
                                                   " plans scored");
  }
  const fs::path out(args.out);
  if (!args.out.empty())
    check_directory_creatable(out);

  print_header();
  Progress progress("score-plans", entries.size());
  std::size_t passed = 0;
  for (const auto& e : entries) {
    progress.advance(0, shortened(e.file));
    std::optional<fs::path> prefix;
    if (!args.out.empty()) {
      const std::string stem = fs::path(e.file).stem().string();
      prefix = out / stem / stem;
    }
    const FloorplanScore s = experiment::score_floorplan(e, args.plan_dir, prefix);
    passed += s.pass ? 1 : 0;
    clear_progress_line();
    print_row(e, s);
    progress.advance(1);
  }
  progress.finish();
  if (!args.out.empty())
    std::printf("map outputs in %s/<plan>/\n", out.string().c_str());
  std::printf("%zu/%zu plans pass\n", passed, entries.size());
  return passed >= min_pass ? 0 : 1;
}

}  // namespace hycar::cli
