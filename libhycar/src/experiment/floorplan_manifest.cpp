#include "hycar/experiment/floorplan_manifest.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>

#include "hycar/core/input_error.h"

namespace hycar::experiment {
namespace fs = std::filesystem;
using nlohmann::json;

const char* to_string(FloorplanVerdict verdict) {
  switch (verdict) {
    case FloorplanVerdict::Yes:
      return "yes";
    case FloorplanVerdict::YesWithDifficulty:
      return "yes-with-difficulty";
    case FloorplanVerdict::Unreasonable:
      return "unreasonable";
  }
  return "?";
}

namespace {

// A value as the message quotes it: short, and printable whatever bytes the file holds.
std::string quoted(const json& v) {
  std::string text = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > 40)
    text = text.substr(0, 37) + "...";
  return text;
}

// Reads one entry, naming the manifest, the entry and the key in every refusal.
class EntryReader {
 public:
  EntryReader(const fs::path& manifest, std::string entry)
      : manifest_(manifest), entry_(std::move(entry)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError({.file = manifest_.string(), .entity = entry_ + ", " + key}, problem);
  }

  const json& required(const json& object, const std::string& key, const std::string& name) const {
    const auto it = object.find(key);
    if (it == object.end())
      fail(name, "missing");
    return *it;
  }

  double number(const json& v, const std::string& name) const {
    if (!v.is_number())
      fail(name, "expected a number, got " + quoted(v));
    return v.get<double>();
  }

  // [a, b], two numbers.
  std::pair<double, double> pair(const json& v, const std::string& name,
                                 const std::string& what) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(name, "expected " + what + ", got " + quoted(v));
    return {v[0].get<double>(), v[1].get<double>()};
  }

  FloorplanCheck check(const json& c) const {
    if (!c.is_object())
      fail("check", "expected an object, got " + quoted(c));
    FloorplanCheck k;
    const auto [ex, ey] = pair(required(c, "extent_m", "check.extent_m"), "check.extent_m",
                               "[x, y], two numbers in metres");
    if (!(ex > 0 && ey > 0))
      fail("check.extent_m", "both sides must be > 0 m, got " + quoted(c.at("extent_m")));
    k.extent_x = ex;
    k.extent_y = ey;

    const auto [lo, hi] = pair(required(c, "free_area_m2", "check.free_area_m2"),
                               "check.free_area_m2", "[min, max], two numbers in m2");
    if (!(lo >= 0 && lo <= hi))
      fail("check.free_area_m2", "expected 0 <= min <= max, got " + quoted(c.at("free_area_m2")));
    k.free_area_min = lo;
    k.free_area_max = hi;

    if (c.contains("extent_tol")) {
      k.extent_tol = number(c.at("extent_tol"), "check.extent_tol");
      if (!(k.extent_tol >= 0))
        fail("check.extent_tol", "must be >= 0, got " + quoted(c.at("extent_tol")));
    }
    if (c.contains("min_regions")) {
      const json& v = c.at("min_regions");
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1'000'000'000)
        fail("check.min_regions", "expected a whole number >= 0, got " + quoted(v));
      k.min_regions = v.get<int>();
    }
    if (c.contains("connected_fraction_min") && !c.at("connected_fraction_min").is_null()) {
      const json& v = c.at("connected_fraction_min");
      const double f = number(v, "check.connected_fraction_min");
      if (!(f >= 0 && f <= 1))
        fail("check.connected_fraction_min", "expected a share in 0..1 or null, got " + quoted(v));
      k.connected_fraction_min = f;
    }
    if (c.contains("paths")) {
      const json& paths = c.at("paths");
      if (!paths.is_array())
        fail("check.paths", "expected a list of pairs of points, got " + quoted(paths));
      for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string name = "check.paths[" + std::to_string(i) + "]";
        const json& p = paths[i];
        if (!p.is_array() || p.size() != 2)
          fail(name, "expected a pair of points [{\"xy_m\": [x, y]}, ...], got " + quoted(p));
        mrpt::math::TPoint2D ends[2];
        for (std::size_t e = 0; e < 2; ++e) {
          const std::string point = name + "[" + std::to_string(e) + "]";
          if (!p[e].is_object())
            fail(point, "expected {\"xy_m\": [x, y]}, got " + quoted(p[e]));
          const auto [x, y] = pair(required(p[e], "xy_m", point + ".xy_m"), point + ".xy_m",
                                   "[x, y], two numbers in metres");
          ends[e] = {x, y};
        }
        k.paths.emplace_back(ends[0], ends[1]);
      }
    }
    return k;
  }

 private:
  const fs::path& manifest_;
  std::string entry_;
};

FloorplanVerdict verdict_of(const EntryReader& r, const json& v) {
  if (v == "yes")
    return FloorplanVerdict::Yes;
  if (v == "yes-with-difficulty")
    return FloorplanVerdict::YesWithDifficulty;
  if (v == "unreasonable")
    return FloorplanVerdict::Unreasonable;
  r.fail("verdict", "expected yes, yes-with-difficulty or unreasonable, got " + quoted(v));
}

json parse(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError({.file = path.string()}, "is a directory, not a manifest");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError({.file = path.string()},
                     fs::exists(path, ec) ? "cannot be read" : "no such manifest");
  }
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    // nlohmann's message starts with its own error code, which tells a user nothing.
    std::string why = e.what();
    const auto code_end = why.find("] ");
    if (why.rfind("[json.exception", 0) == 0 && code_end != std::string::npos)
      why.erase(0, code_end + 2);
    throw InputError({.file = path.string()}, "is not JSON: " + why);
  }
}

}  // namespace

std::vector<FloorplanEntry> load_floorplan_manifest(const fs::path& path) {
  const json j = parse(path);
  if (!j.is_array()) {
    throw InputError({.file = path.string()},
                     std::string("expected a JSON list of plan entries, got ") +
                         (j.is_object() ? "an object" : "a " + std::string(j.type_name())));
  }
  if (j.empty())
    throw InputError({.file = path.string()}, "lists no plans");

  std::vector<FloorplanEntry> entries;
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& e = j[i];
    std::string entry = "entry " + std::to_string(i + 1);
    if (!e.is_object()) {
      throw InputError({.file = path.string(), .entity = entry},
                       "expected an object with file, verdict and check, got " + quoted(e));
    }
    const EntryReader bare(path, entry);
    const json& file = bare.required(e, "file", "file");
    if (!file.is_string() || file.get<std::string>().empty())
      bare.fail("file", "expected the plan's file name, got " + quoted(file));
    FloorplanEntry out;
    out.file = file.get<std::string>();
    const EntryReader r(path, entry + " (" + out.file + ")");
    // Two entries for one plan would score it twice and write its outputs over each other.
    if (const auto [it, fresh] = seen.emplace(out.file, i + 1); !fresh)
      r.fail("file", "the same plan as entry " + std::to_string(it->second));
    out.verdict = verdict_of(r, r.required(e, "verdict", "verdict"));
    out.check = r.check(r.required(e, "check", "check"));
    entries.push_back(std::move(out));
  }
  return entries;
}

}  // namespace hycar::experiment
