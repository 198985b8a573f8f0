// The floor-plan manifest hycar score-plans reads: what it takes from an entry, and that anything
// wrong in it is one error naming the file, the entry and the key.
#include <catch2/catch.hpp>

#include <fstream>

#include "hycar/core/input_error.h"
#include "hycar/experiment/floorplan_manifest.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::experiment;
using Catch::Matchers::Contains;

namespace {

// A valid entry, with `check_extra` spliced into its check (a leading comma is added).
std::string entry(const std::string& file, const std::string& check_extra = {},
                  const std::string& verdict = "yes") {
  return R"({"file": ")" + file + R"(", "verdict": ")" + verdict +
         R"(", "check": {"extent_m": [10, 8], "free_area_m2": [60, 76])" +
         (check_extra.empty() ? "" : ", " + check_extra) + "}}";
}

// The entries as a JSON list. (Appended, not `"[" + entry`: GCC 12 warns falsely on that,
// -Wrestrict.)
std::string list(std::initializer_list<std::string> entries) {
  std::string out = "[";
  for (const auto& e : entries) {
    if (out.size() > 1)
      out += ", ";
    out += e;
  }
  out += "]";
  return out;
}

std::vector<FloorplanEntry> load_manifest(const test::TempDir& dir, const std::string& text) {
  const auto path = dir.file("manifest.json");
  std::ofstream(path) << text;
  return load_floorplan_manifest(path);
}

std::string manifest_error(const std::string& text) {
  test::TempDir dir;
  try {
    load_manifest(dir, text);
  } catch (const InputError& e) {
    const std::string what = e.what();
    // One line, naming the manifest.
    CHECK(what.find('\n') == std::string::npos);
    CHECK_THAT(what, Contains("manifest.json"));
    return what;
  }
  return "no error";
}

}  // namespace

TEST_CASE("[floorplans] a manifest entry is read with the reference scorer's defaults",
          "[experiment][floorplans]") {
  test::TempDir dir;
  const auto entries = load_manifest(
      dir, list({entry("a.dxf"),
                 entry("b.dxf",
                       R"("extent_tol": 0.1, "min_regions": 4, "connected_fraction_min": 0.9,
                               "paths": [[{"xy_m": [1, 2], "label": "A"}, {"xy_m": [3.5, -4]}]],
                               "note": "not read")",
                       "unreasonable")}));
  REQUIRE(entries.size() == 2);
  const auto& a = entries[0].check;
  CHECK(entries[0].file == "a.dxf");
  CHECK(entries[0].verdict == FloorplanVerdict::Yes);
  CHECK(a.extent_x == 10);
  CHECK(a.extent_y == 8);
  CHECK(a.free_area_min == 60);
  CHECK(a.free_area_max == 76);
  CHECK(a.extent_tol == 0.05);
  CHECK(a.min_regions == 1);
  CHECK_FALSE(a.connected_fraction_min);
  CHECK(a.paths.empty());

  const auto& b = entries[1].check;
  CHECK(entries[1].verdict == FloorplanVerdict::Unreasonable);
  CHECK(b.extent_tol == 0.1);
  CHECK(b.min_regions == 4);
  REQUIRE(b.connected_fraction_min);
  CHECK(*b.connected_fraction_min == 0.9);
  REQUIRE(b.paths.size() == 1);
  CHECK(b.paths[0].first.x == 1);
  CHECK(b.paths[0].first.y == 2);
  CHECK(b.paths[0].second.x == 3.5);
  CHECK(b.paths[0].second.y == -4);
  CHECK(std::string(to_string(FloorplanVerdict::YesWithDifficulty)) == "yes-with-difficulty");
}

TEST_CASE("[floorplans] a null connected_fraction_min is no check", "[experiment][floorplans]") {
  test::TempDir dir;
  const auto entries =
      load_manifest(dir, list({entry("a.dxf", R"("connected_fraction_min": null)")}));
  REQUIRE(entries.size() == 1);
  CHECK_FALSE(entries[0].check.connected_fraction_min);
}

TEST_CASE("[floorplans] a missing or mistyped key names the entry and the key",
          "[experiment][floorplans]") {
  const std::string ok = entry("a.dxf");
  CHECK_THAT(manifest_error(list(
                 {ok, R"({"file": "b.dxf", "verdict": "yes", "check": {"extent_m": [1, 2]}})"})),
             Contains("entry 2 (b.dxf), check.free_area_m2: missing"));
  CHECK_THAT(manifest_error(list({ok, R"({"file": "b.dxf", "verdict": "yes",
                       "check": {"extent_m": "wide", "free_area_m2": [1, 2]}})"})),
             Contains("entry 2 (b.dxf), check.extent_m: expected [x, y]"));
  CHECK_THAT(manifest_error(list({entry("a.dxf", R"("min_regions": 2.5)")})),
             Contains("entry 1 (a.dxf), check.min_regions"));
  CHECK_THAT(manifest_error(list({entry("a.dxf", R"("connected_fraction_min": "most")")})),
             Contains("check.connected_fraction_min: expected a number"));
  CHECK_THAT(manifest_error(list({entry("a.dxf", R"("connected_fraction_min": 1.5)")})),
             Contains("check.connected_fraction_min"));
  CHECK_THAT(manifest_error(list({entry("a.dxf", R"("extent_tol": null)")})),
             Contains("check.extent_tol: expected a number"));
  CHECK_THAT(
      manifest_error(list({entry("a.dxf", R"("paths": [[{"xy_m": [1, 2]}, {"xy": [3, 4]}]])")})),
      Contains("check.paths[0][1].xy_m: missing"));
  CHECK_THAT(manifest_error(list({entry("a.dxf", R"("paths": [[{"xy_m": [1, 2]}]])")})),
             Contains("check.paths[0]: expected a pair"));
  CHECK_THAT(manifest_error(R"([{"verdict": "yes", "check": {}}])"),
             Contains("entry 1, file: missing"));
  CHECK_THAT(
      manifest_error(list({entry("a.dxf", "", "maybe")})),
      Contains("entry 1 (a.dxf), verdict: expected yes, yes-with-difficulty or unreasonable"));
  CHECK_THAT(manifest_error(R"([{"file": "a.dxf", "verdict": "yes"}])"),
             Contains("entry 1 (a.dxf), check: missing"));
  CHECK_THAT(manifest_error(list({entry("a.dxf"), entry("a.dxf")})),
             Contains("entry 2 (a.dxf), file: the same plan as entry 1"));
  CHECK_THAT(manifest_error(R"(["a.dxf"])"), Contains("entry 1: expected an object"));
}

TEST_CASE("[floorplans] a manifest that is no JSON list is refused", "[experiment][floorplans]") {
  CHECK_THAT(manifest_error("[{\"file\": "), Contains("is not JSON"));
  CHECK_THAT(manifest_error(R"({"plans": []})"), Contains("expected a JSON list of plan entries"));
  CHECK_THAT(manifest_error("[]"), Contains("lists no plans"));
  test::TempDir dir;
  try {
    load_floorplan_manifest(dir.file("none.json"));
    FAIL("a missing manifest was read");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("none.json: no such manifest"));
  }
}
