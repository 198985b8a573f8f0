// Regression tests on what fuzz_dxf found in the DXF pipeline (tests/fuzz/, tools/fuzz.sh): the
// inputs as it wrote them, through Environment::build as hycar-dxf2topo runs it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "hycar/core/input_error.h"
#include "hycar/maps/environment.h"

namespace {

const std::filesystem::path kFuzzData = std::filesystem::path(HYCAR_TEST_DATA_DIR) / "fuzz";

}  // namespace

TEST_CASE("a drawing with walls 6e12 m from the origin is refused at once, in one line",
          "[maps][fuzz]") {
  // Its walls went into SegmentGrid half a cell at a time, 10 GB of buckets before anything
  // refused it; their keys also overflowed its signed hash (UBSan's finding).
  const auto dxf = kFuzzData / "far-away.dxf";
  try {
    (void)hycar::maps::Environment::build(dxf, hycar::maps::MapsConfig::load({}), true);
    FAIL("not refused");
  } catch (const hycar::InputError& e) {
    CHECK_THAT(e.what(),
               Catch::Matchers::StartsWith(dxf.string() + ": the walls are ") &&
                   Catch::Matchers::Contains(" km long in all, more than any floor plan"));
  }
}
