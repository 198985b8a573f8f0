#include "hycar/experiment/batch_shards.h"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"

namespace hycar::experiment {
namespace fs = std::filesystem;

std::string effective_config(const ExperimentScenario& scenario) {
  std::ostringstream o;
  scenario.write(o);
  return o.str();
}

namespace {

constexpr const char* kFormat = "hycar-shard";
constexpr int kVersion = 1;

std::optional<std::string> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in)
    return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

// A run's config.ini is the batch's configuration with, for a one_per_run mission, the run's
// own goal: [mission] goals and order are the only lines that differ from run to run.
std::vector<std::string> comparable_config(const std::string& text) {
  std::vector<std::string> kept;
  std::string section;
  for (const auto& line : lines_of(text)) {
    if (!line.empty() && line.front() == '[')
      section = line;
    if (section == "[mission]" && (line.rfind("goals =", 0) == 0 || line.rfind("order =", 0) == 0))
      continue;
    kept.push_back(line);
  }
  return kept;
}

// Where two configurations part, as "[section] key: 'a' against 'b'".
std::string first_difference(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::string section;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!a[i].empty() && a[i].front() == '[')
      section = a[i];
    if (a[i] == b[i])
      continue;
    const auto ka = a[i].find(" = "), kb = b[i].find(" = ");
    if (ka != std::string::npos && kb != std::string::npos &&
        a[i].compare(0, ka, b[i], 0, kb) == 0) {
      return section + " " + a[i].substr(0, ka) + ": '" + a[i].substr(ka + 3) + "' against '" +
             b[i].substr(kb + 3) + "'";
    }
    return (section.empty() ? "" : section + " ") + "'" + a[i] + "' against '" + b[i] + "'";
  }
  return a.size() < b.size() ? "it ends before '" + b[n] + "'" : "it goes on with '" + a[n] + "'";
}

fs::path canonical_or_self(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p : c;
}

// A run directory's files: relative paths, without hidden leftovers of an interrupted write, and
// for comparing, without timing.json (wall time differs from one execution to the next).
std::set<std::string> run_files(const fs::path& dir, bool with_timing = false) {
  std::set<std::string> files;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (!name.empty() && name.front() == '.') {
      if (it->is_directory())
        it.disable_recursion_pending();
      continue;
    }
    if (it->is_directory())
      continue;
    const std::string rel = fs::relative(it->path(), dir).generic_string();
    if (with_timing || rel != "timing.json")
      files.insert(rel);
  }
  return files;
}

// Empty when the two runs hold the same bytes, else the first file that tells them apart.
std::string run_difference(const fs::path& a, const fs::path& b) {
  const auto fa = run_files(a), fb = run_files(b);
  for (const auto& f : fa) {
    if (!fb.count(f))
      return f + " is only in the first";
  }
  for (const auto& f : fb) {
    if (!fa.count(f))
      return f + " is only in the second";
  }
  for (const auto& f : fa) {
    if (slurp(a / f) != slurp(b / f))
      return f + " differs";
  }
  return {};
}

// Copies (or hard-links) a run directory's files, hidden leftovers excepted, into `to`.
void bring_run(const fs::path& from, const fs::path& to, bool link) {
  fs::create_directories(to);
  for (const auto& f : run_files(from, true)) {
    const fs::path target = to / f;
    fs::create_directories(target.parent_path());
    std::error_code ec;
    if (link)
      fs::create_hard_link(from / f, target, ec);
    if (!link || ec)
      fs::copy_file(from / f, target, fs::copy_options::overwrite_existing);
  }
}

std::string list_runs(const std::vector<int>& runs) {
  std::string s;
  for (std::size_t i = 0; i < runs.size() && i < 8; ++i)
    s += (i ? ", " : "") + std::to_string(runs[i]);
  if (runs.size() > 8)
    s += " and " + std::to_string(runs.size() - 8) + " more";
  return s;
}

InputError refused(const fs::path& where, const std::string& problem) {
  return InputError({.file = where.string()}, problem);
}

}  // namespace

std::string ShardRecord::file_name(const Shard& shard) {
  return "shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json";
}

void ShardRecord::write(const fs::path& dir) const {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["shard"] = shard.index;
  j["shards"] = shard.count;
  j["scenario"] = batch.scenario_file;
  j["name"] = batch.scenario_name;
  j["base_seed"] = batch.base_seed;
  j["runs"] = batch.runs;
  j["correct_xy"] = batch.correct_xy;
  nlohmann::json runs = nlohmann::json::array();
  for (int i = 0; i < batch.runs; ++i) {
    if (shard.has(i))
      runs.push_back(i);
  }
  j["shard_runs"] = runs;
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& [run, error] : batch.failed)
    failed.push_back({{"run", run}, {"error", error}});
  j["failed"] = failed;
  j["config"] = config;
  hycar::write_atomically(dir / file_name(shard), [&](std::ostream& o) { o << j.dump(1) << "\n"; });
}

ShardRecord ShardRecord::read(const fs::path& file) {
  const auto text = slurp(file);
  if (!text)
    throw refused(file, "cannot be read");
  ShardRecord r;
  try {
    const auto j = nlohmann::json::parse(*text);
    if (j.at("format") != kFormat)
      throw refused(file, "is not a hycar shard record");
    if (j.at("version") != kVersion)
      throw refused(file, "is a shard record of version " + j.at("version").dump() +
                              "; this hycar reads version " + std::to_string(kVersion));
    r.shard.index = j.at("shard").get<int>();
    r.shard.count = j.at("shards").get<int>();
    r.batch.scenario_file = j.at("scenario").get<std::string>();
    r.batch.scenario_name = j.at("name").get<std::string>();
    r.batch.base_seed = j.at("base_seed").get<std::uint64_t>();
    r.batch.runs = j.at("runs").get<int>();
    r.batch.correct_xy = j.at("correct_xy").get<double>();
    for (const auto& f : j.at("failed"))
      r.batch.failed[f.at("run").get<int>()] = f.at("error").get<std::string>();
    r.config = j.at("config").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw refused(file, std::string("is not a shard record: ") + e.what());
  }
  return r;
}

MergeOutcome merge_shards(const std::vector<fs::path>& dirs, const fs::path& out,
                          const MergeOptions& options) {
  // The directories, each once, and every shard record in them.
  std::vector<fs::path> sources;
  std::set<fs::path> seen;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec))
      throw refused(d, "no such directory");
    if (seen.insert(canonical_or_self(d)).second)
      sources.push_back(d);
  }
  if (sources.empty())
    throw InputError({}, "hycar merge needs at least one directory");
  static const std::regex record_name(R"(shard-([0-9]+)-of-([0-9]+)\.json)");
  static const std::regex run_name(R"(run-([0-9]{3,9}))");
  struct Found {
    fs::path file;
    ShardRecord record;
  };
  std::vector<Found> records;
  const fs::path out_canonical = canonical_or_self(out);
  for (const auto& d : sources) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d)) {
      if (e.is_regular_file() && std::regex_match(e.path().filename().string(), record_name))
        files.push_back(e.path());
    }
    // The output of an earlier merge may be named too: its runs are checked like the others.
    if (files.empty() && canonical_or_self(d) != out_canonical)
      throw refused(d,
                    "holds no shard record (shard-K-of-M.json): hycar merge joins the "
                    "directories that hycar batch --shard K/M wrote");
    std::sort(files.begin(), files.end());
    for (const auto& f : files)
      records.push_back({f, ShardRecord::read(f)});
  }

  if (records.empty())
    throw refused(sources.front(),
                  "holds no shard record (shard-K-of-M.json): hycar merge "
                  "joins the directories that hycar batch --shard K/M wrote");
  // They must all be shards of one batch.
  const Found& ref = records.front();
  const auto ref_config = lines_of(ref.record.config);
  for (const auto& [file, r] : records) {
    const auto against = " as in " + ref.file.string();
    if (r.batch.scenario_file != ref.record.batch.scenario_file)
      throw refused(file, "names the scenario '" + r.batch.scenario_file + "', not '" +
                              ref.record.batch.scenario_file + "'" + against +
                              ": run every shard with the same scenario path");
    if (r.config != ref.record.config)
      throw refused(file, "is a shard of another scenario than " + ref.file.string() +
                              ": the configuration differs at " +
                              first_difference(lines_of(r.config), ref_config));
    if (r.batch.base_seed != ref.record.batch.base_seed)
      throw refused(file, "has base seed " + std::to_string(r.batch.base_seed) + ", not " +
                              std::to_string(ref.record.batch.base_seed) + against);
    if (r.batch.runs != ref.record.batch.runs)
      throw refused(file, "is a shard of a batch of " + std::to_string(r.batch.runs) +
                              " runs, not " + std::to_string(ref.record.batch.runs) + against);
  }
  MergeOutcome outcome;
  outcome.batch = ref.record.batch;
  outcome.batch.failed.clear();
  outcome.shard_records = static_cast<int>(records.size());
  const int runs = outcome.batch.runs;

  // The finished runs, each from one place: the output's own copy first (nothing to bring
  // then), then the directories in the order given. Every copy is checked against the batch.
  const auto ref_comparable = comparable_config(ref.record.config);
  std::map<int, fs::path> chosen;
  std::vector<fs::path> places;
  std::error_code ec;
  if (fs::is_directory(out, ec))
    places.push_back(out);
  for (const auto& d : sources) {
    if (canonical_or_self(d) != out_canonical)
      places.push_back(d);
  }
  for (const auto& d : places) {
    for (const auto& e : fs::directory_iterator(d)) {
      std::smatch m;
      const std::string name = e.path().filename().string();
      if (!e.is_directory() || !std::regex_match(name, m, run_name))
        continue;
      const int i = std::stoi(m[1].str());
      if (i >= runs || batch_run_dir({}, i).string() != name ||
          !fs::exists(e.path() / "metrics.json"))
        continue;
      const std::string want_seed = std::to_string(outcome.batch.base_seed + i) + "\n";
      const auto seed = slurp(e.path() / "seed");
      if (seed != want_seed)
        throw refused(e.path(),
                      "has seed " + (seed ? seed->substr(0, seed->find('\n')) : "(none)") +
                          ", but run " + std::to_string(i) + " of a batch with base seed " +
                          std::to_string(outcome.batch.base_seed) + " has seed " +
                          want_seed.substr(0, want_seed.size() - 1));
      const auto config = slurp(e.path() / "config.ini");
      const auto comparable = comparable_config(config.value_or(""));
      if (comparable != ref_comparable)
        throw refused(e.path() / "config.ini", "is another scenario's than " + ref.file.string() +
                                                   ": " +
                                                   first_difference(comparable, ref_comparable));
      const auto it = chosen.find(i);
      if (it == chosen.end()) {
        chosen[i] = e.path();
        continue;
      }
      if (canonical_or_self(it->second) == canonical_or_self(e.path()))
        continue;
      const std::string diff = run_difference(it->second, e.path());
      if (!diff.empty())
        throw refused(e.path(), "is run " + std::to_string(i) + " again, but not the same as " +
                                    it->second.string() + " (" + diff +
                                    "): remove one of them, or run it again");
    }
  }

  for (const auto& [file, r] : records) {
    for (const auto& [i, error] : r.batch.failed) {
      if (i < runs && !chosen.count(i))
        outcome.batch.failed.emplace(i, error);
    }
  }
  for (int i = 0; i < runs; ++i) {
    if (!chosen.count(i) && !outcome.batch.failed.count(i))
      outcome.missing.push_back(i);
  }
  if (!outcome.missing.empty() && !options.allow_gaps)
    throw InputError({}, "run" + std::string(outcome.missing.size() > 1 ? "s " : " ") +
                             list_runs(outcome.missing) + " of " + std::to_string(runs) +
                             " in none of the directories: run their shards again (hycar batch "
                             "--shard K/M goes on where it stopped), or pass --allow-gaps");

  // Everything checked: bring the runs in, then summarise.
  hycar::ensure_writable_directory(out);
  for (const auto& [i, from] : chosen) {
    const fs::path target = batch_run_dir(out, i);
    ++outcome.finished;
    if (canonical_or_self(from) == canonical_or_self(target))
      continue;
    // A run appears whole: its files go to a hidden staging directory, renamed into place.
    const fs::path staging =
        out / (".hycar-merge-" + std::to_string(::getpid()) + "-" + target.filename().string());
    fs::remove_all(staging);
    bring_run(from, staging, options.link);
    fs::remove_all(target);  // an unfinished run's leftovers
    fs::rename(staging, target);
    ++outcome.copied;
  }
  write_batch_summary(outcome.batch, out);
  return outcome;
}

}  // namespace hycar::experiment
