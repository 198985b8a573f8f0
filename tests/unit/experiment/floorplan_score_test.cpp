// The floor-plan scorer behind hycar score-plans: its checks alone, then whole plans of the
// project's corpus (tests/data/plans/) and a plan no conversion can make a map of.
#include <catch2/catch.hpp>

#include <filesystem>

#include "hycar/experiment/floorplan_score.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/environment.h"
#include "support/blueprints.h"
#include "support/paths.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::experiment;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

FloorplanCheck house_check() {
  FloorplanCheck c;
  c.extent_x = 10;
  c.extent_y = 8;
  c.free_area_min = 60;
  c.free_area_max = 76;
  c.min_regions = 3;
  c.connected_fraction_min = 0.9;
  return c;
}

FloorplanMeasures house_measures() {
  return {.extent_x = 10.2,
          .extent_y = 8.2,
          .free_area = 68,
          .regions = 5,
          .connected_share = 1.0,
          .paths_ok = 2,
          .paths_total = 2};
}

// layer0.dxf: a 10 x 8 m house of three rooms (Living, Kitchen, Bedroom) joined by doors, with
// a path from the living room to each of the others.
FloorplanEntry layer0() {
  FloorplanEntry e;
  e.file = "layer0.dxf";
  e.check = house_check();
  e.check.paths = {{{2.5, 1.0}, {5.0, 6.0}}, {{2.5, 1.0}, {7.5, 1.0}}};
  return e;
}

// Two rooms of 3.0 and 1.5 m2, each sealed by its walls: no door joins them.
fs::path sealed_rooms(const test::TempDir& dir) {
  const fs::path p = dir.file("sealed.dxf");
  maps::DxfWriter w(6);
  using V = maps::DxfWriter::Vertex;
  auto rect = [&](double x0, double y0, double x1, double y1) {
    w.polyline("WALLS", {V{x0, y0}, V{x1, y0}, V{x1, y1}, V{x0, y1}}, true);
  };
  rect(0.0, 0.0, 3.3, 1.7);
  rect(0.1, 0.1, 2.1, 1.6);
  rect(2.2, 0.1, 3.2, 1.6);
  w.save(p);
  return p;
}

}  // namespace

TEST_CASE("[floorplans] a conversion that meets every check fails none",
          "[experiment][floorplans]") {
  CHECK(failed_checks(house_check(), house_measures()).empty());
}

TEST_CASE("[floorplans] each check a conversion misses is named with its figures",
          "[experiment][floorplans]") {
  const FloorplanCheck c = house_check();
  FloorplanMeasures m = house_measures();
  SECTION("extent: beyond tol * extent + 0.3 m on one side") {
    m.extent_x = 11.0;
    CHECK(failed_checks(c, m) == std::vector<std::string>{"extent 11.0x8.2 (want 10x8)"});
    m.extent_x = 10.7;  // within 0.8 m
    CHECK(failed_checks(c, m).empty());
    m.extent_y = 7.1;
    CHECK(failed_checks(c, m) == std::vector<std::string>{"extent 10.7x7.1 (want 10x8)"});
  }
  SECTION("free area: outside its range") {
    m.free_area = 59.4;
    CHECK(failed_checks(c, m) == std::vector<std::string>{"free 59 m2 (want 60-76)"});
    m.free_area = 77;
    CHECK(failed_checks(c, m) == std::vector<std::string>{"free 77 m2 (want 60-76)"});
  }
  SECTION("regions: fewer than min_regions") {
    m.regions = 2;
    CHECK(failed_checks(c, m) == std::vector<std::string>{"regions 2 < 3"});
  }
  SECTION("connected share: below its minimum, and no check when it has none") {
    m.connected_share = 0.5;
    CHECK(failed_checks(c, m) == std::vector<std::string>{"connected 0.50 < 0.9"});
    FloorplanCheck none = c;
    none.connected_fraction_min.reset();
    CHECK(failed_checks(none, m).empty());
  }
  SECTION("paths: one not found") {
    m.paths_ok = 1;
    CHECK(failed_checks(c, m) == std::vector<std::string>{"paths 1/2"});
  }
  SECTION("several at once, in the reference scorer's order") {
    m.free_area = 10;
    m.regions = 1;
    m.paths_ok = 0;
    CHECK(failed_checks(c, m) ==
          std::vector<std::string>{"free 10 m2 (want 60-76)", "regions 1 < 3", "paths 0/2"});
  }
}

TEST_CASE("[floorplans] the connected share is the largest set of joined regions' share",
          "[experiment][floorplans]") {
  test::TempDir dir;
  SECTION("two rooms joined by a door: all of it") {
    const fs::path p = dir.file("two_rooms.dxf");
    test::write_two_rooms(p, {});
    const auto env = maps::Environment::build(p, maps::MapsConfig{}, true);
    const ConnectedShare c = largest_connected_share(*env.topology);
    CHECK(c.share == Approx(1.0));
    CHECK(c.free_area == Approx(test::kTwoRoomsFreeArea).epsilon(0.03));
  }
  SECTION("two sealed rooms of 3.0 and 1.5 m2: the larger one's share") {
    const auto env = maps::Environment::build(sealed_rooms(dir), maps::MapsConfig{}, true);
    const ConnectedShare c = largest_connected_share(*env.topology);
    CHECK(c.free_area == Approx(4.5).epsilon(0.03));
    CHECK(c.share == Approx(2.0 / 3.0).epsilon(0.03));
  }
}

TEST_CASE("[floorplans] a plan of the corpus that meets its check passes",
          "[experiment][floorplans]") {
  const FloorplanScore s = score_floorplan(layer0(), test::kTestPlansDir);
  INFO("failed: " << Catch::Detail::stringify(s.failed) << "; error: " << s.error);
  CHECK(s.converted);
  CHECK_FALSE(s.refused);
  CHECK(s.failed.empty());
  CHECK(s.pass);
  // The figures the checks were made on, at 5 cm cells.
  CHECK(s.measured.extent_x == Approx(10).margin(0.8));
  CHECK(s.measured.regions >= 3);
  CHECK(s.measured.connected_share > 0.9);
  CHECK(s.measured.paths_ok == 2);
  CHECK(s.measured.paths_total == 2);
}

TEST_CASE("[floorplans] a plan whose check its conversion misses fails on that check",
          "[experiment][floorplans]") {
  SECTION("a free-area range the house is not in") {
    FloorplanEntry e = layer0();
    e.check.free_area_min = 10;
    e.check.free_area_max = 20;
    const FloorplanScore s = score_floorplan(e, test::kTestPlansDir);
    CHECK(s.converted);
    CHECK_FALSE(s.pass);
    REQUIRE(s.failed.size() == 1);
    CHECK_THAT(s.failed[0], StartsWith("free ") && Contains("(want 10-20)"));
  }
  SECTION("a path to a point outside the house") {
    FloorplanEntry e = layer0();
    e.check.paths.push_back({{2.5, 1.0}, {-5.0, -5.0}});
    const FloorplanScore s = score_floorplan(e, test::kTestPlansDir);
    CHECK_FALSE(s.pass);
    CHECK(s.measured.paths_ok == 2);
    CHECK(s.failed == std::vector<std::string>{"paths 2/3"});
  }
  SECTION("a path between two rooms no door joins") {
    test::TempDir dir;
    FloorplanEntry e;
    e.file = sealed_rooms(dir).filename().string();
    e.check = {.extent_x = 3.3, .extent_y = 1.7, .free_area_min = 4, .free_area_max = 5};
    // Both places are free, more than the robot's radius from the walls, in the two rooms.
    e.check.paths = {{{0.8, 0.85}, {1.6, 0.85}}, {{0.8, 0.85}, {2.7, 0.85}}};
    const FloorplanScore s = score_floorplan(e, dir.path());
    CHECK(s.converted);
    CHECK(s.measured.paths_ok == 1);
    CHECK(s.failed == std::vector<std::string>{"paths 1/2"});
  }
  SECTION("an unreasonable plan converted into a map that misses its check") {
    FloorplanEntry e = layer0();
    e.verdict = FloorplanVerdict::Unreasonable;
    e.check.min_regions = 100;
    const FloorplanScore s = score_floorplan(e, test::kTestPlansDir);
    CHECK_FALSE(s.pass);
    CHECK_FALSE(s.refused);
    CHECK(s.failed.size() == 1);
  }
}

TEST_CASE("[floorplans] a refused conversion passes an unreasonable plan only",
          "[experiment][floorplans]") {
  test::TempDir dir;
  FloorplanEntry e = layer0();
  test::write_two_lines(dir.file("two_lines.dxf"));
  e.file = "two_lines.dxf";
  SECTION("unreasonable: refused cleanly, a pass") {
    e.verdict = FloorplanVerdict::Unreasonable;
    const FloorplanScore s = score_floorplan(e, dir.path());
    CHECK(s.pass);
    CHECK(s.refused);
    CHECK_FALSE(s.converted);
    CHECK_THAT(s.error, Contains("free space"));
    // The first line of the message, without the plan's path, which the table shows anyway.
    CHECK(s.error.find('\n') == std::string::npos);
    CHECK(s.error.find(dir.path().string()) == std::string::npos);
  }
  SECTION("yes: a failure, with the reason") {
    e.verdict = FloorplanVerdict::Yes;
    const FloorplanScore s = score_floorplan(e, dir.path());
    CHECK_FALSE(s.pass);
    CHECK(s.refused);
    CHECK_THAT(s.error, Contains("free space"));
  }
}

TEST_CASE("[floorplans] a plan missing from the plan directory fails", "[experiment][floorplans]") {
  test::TempDir dir;
  FloorplanEntry e = layer0();
  e.verdict = FloorplanVerdict::Unreasonable;  // not even an unreasonable plan passes unread
  const FloorplanScore s = score_floorplan(e, dir.path());
  CHECK_FALSE(s.pass);
  CHECK_FALSE(s.converted);
  CHECK_FALSE(s.refused);
  CHECK_THAT(s.error, Contains("missing file"));
}

TEST_CASE("[floorplans] with outputs, the map's grid and topology files are written",
          "[experiment][floorplans]") {
  test::TempDir dir;
  const FloorplanScore s =
      score_floorplan(layer0(), test::kTestPlansDir, dir.path() / "layer0" / "layer0");
  CHECK(s.pass);
  for (const char* suffix : {".topo.json", ".topo.png", ".dot", ".gridmap.gz", ".pgm", ".png"})
    CHECK(fs::exists(dir.path() / "layer0" / ("layer0" + std::string(suffix))));
}
