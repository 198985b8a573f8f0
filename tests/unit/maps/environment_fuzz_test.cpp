// Regression tests on what fuzz_dxf found in the DXF pipeline (tests/fuzz/, tools/fuzz.sh): the
// inputs as it wrote them, through Environment::build as hycar-dxf2topo runs it.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "hycar/config/config_file.h"
#include "hycar/core/bounded_read.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/environment.h"
#include "support/paths.h"

using hycar::test::kFuzzDataDir;

TEST_CASE("a drawing with walls 6e12 m from the origin is refused at once, in one line",
          "[maps][fuzz]") {
  // Its walls went into SegmentGrid half a cell at a time, 10 GB of buckets before anything
  // refused it; their keys also overflowed its signed hash (UBSan's finding). At the default
  // resolution the grid's cap refuses it first now; cells 1000 km wide let it through to the walls.
  const auto dxf = kFuzzDataDir / "far-away.dxf";
  const auto coarse = hycar::maps::MapsConfig::load(
      hycar::config::ConfigFile::from_text("[grid]\nresolution = 1000000\n", "coarse.ini"));
  try {
    (void)hycar::maps::Environment::build(dxf, coarse, true);
    FAIL("not refused");
  } catch (const hycar::InputError& e) {
    CHECK_THAT(e.what(),
               Catch::Matchers::StartsWith(dxf.string() + ": the walls are ") &&
                   Catch::Matchers::Contains(" km long in all, more than any floor plan"));
  }
}

TEST_CASE("a stray diagonal line 56 km long converts in little memory", "[maps][fuzz]") {
  // fuzz_dxf's finding in snap_outline_vertices, which bucketed every segment by its bounding box:
  // a long diagonal line filled its 1 m cells quadratically (this file, drawn by hand after it,
  // took 23 GB before the kernel killed the process). The conversion runs here under a 1 GiB
  // memory cap, so that the old bucketing is refused by the cap instead of exhausting the machine,
  // and with 100 m cells, so that the grid's own cap (which refuses the drawing at the default
  // resolution before its free space is computed) lets it through to the walls.
  const auto dxf = kFuzzDataDir / "stray-diagonal.dxf";
  const auto coarse = hycar::maps::MapsConfig::load(
      hycar::config::ConfigFile::from_text("[grid]\nresolution = 100\n", "coarse.ini"));
  const std::string outcome = [&] {
    try {
      return hycar::read_within_memory_cap(dxf, {.mib = 1024, .setting = "the test's cap"}, [&] {
        const auto env = hycar::maps::Environment::build(dxf, coarse, true);
        return std::to_string(env.polygons.free_space().size()) + " free polygons";
      });
    } catch (const hycar::InputError& e) {
      return std::string(e.what());
    }
  }();
  CHECK(outcome == "1 free polygons");
}

TEST_CASE("a drawing 100 km across is refused by the grid's cap before its free space is computed",
          "[maps][fuzz]") {
  // fuzz_dxf's input ran past its 10 s limit under ASan (2.7 s in a release build): the free space
  // of walls 100 km apart was computed first, and then the grid refused them. The walls' extent is
  // now checked against the grid's cap first; the free-space stage never runs.
  const auto dxf = kFuzzDataDir / "slow-huge-extent.dxf";
  bool failed_after_reading = false;
  double polygons_s = -1;
  try {
    (void)hycar::maps::Environment::build(dxf, hycar::maps::MapsConfig::load({}), true, nullptr,
                                          [&](const hycar::maps::Environment& env) {
                                            failed_after_reading = true;
                                            polygons_s = env.timings.polygons_s;
                                          });
    FAIL("not refused");
  } catch (const hycar::InputError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::StartsWith(dxf.string() + ": [grid] max_memory_mib: ") &&
                             Catch::Matchers::Contains("more than the 2048 MiB cap"));
  }
  CHECK(failed_after_reading);
  CHECK(polygons_s == 0);
}

TEST_CASE("the grid's cap counts every array the topology keeps per cell", "[maps][fuzz]") {
  // fuzz_dxf's input: a 248 x 8 m drawing, 24810 x 810 cells at 1 cm. Its conversion peaked at
  // 328 MiB (/usr/bin/time) while the cap reckoned 252 MiB at 13 bytes a cell: the int32 image the
  // topology fills its regions into was not counted. At 17 bytes a cell it needs 326 MiB, and a
  // 300 MiB cap refuses it.
  const auto dxf = kFuzzDataDir / "long-building.dxf";
  const auto capped = hycar::maps::MapsConfig::load(hycar::config::ConfigFile::from_text(
      "[grid]\nresolution = 0.01\nmax_memory_mib = 300\n", "capped.ini"));
  CHECK_THROWS_WITH(hycar::maps::Environment::build(dxf, capped, true),
                    Catch::Matchers::StartsWith(dxf.string() + ": [grid] max_memory_mib: ") &&
                        Catch::Matchers::Contains("need 326 MiB (17 bytes per cell)"));
}

TEST_CASE("a justified TEXT without its alignment point is placed at its insertion point",
          "[maps][fuzz]") {
  // fuzz_dxf's finding: dxflib gives NaN for the alignment point the file leaves out, the NaN
  // became a label's position, and CGAL's exact arithmetic raised SIGFPE on it in the topology.
  const auto dxf = kFuzzDataDir / "text-no-alignment-point.dxf";
  const auto env = hycar::maps::Environment::build(dxf, hycar::maps::MapsConfig::load({}), true);
  REQUIRE_FALSE(env.drawing.labels.empty());
  for (const auto& l : env.drawing.labels) {
    INFO(l.text);
    CHECK(std::isfinite(l.position.x));
    CHECK(std::isfinite(l.position.y));
  }
  CHECK(env.topology);
}
