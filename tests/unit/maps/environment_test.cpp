#include "hycar/maps/environment.h"

#include <catch2/catch.hpp>

#include <cstdlib>

#include "hycar/maps/maps_config.h"
#include "support/blueprints.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;

namespace {

Environment house_at(const test::TempDir& dir, const test::House& spec) {
  const auto path = dir.file("house.dxf");
  test::write_house(path, spec);
  MapsConfig config;
  config.grid.resolution = 0.05;
  return Environment::build(path, config, true);
}

}  // namespace

TEST_CASE("a plan far from the origin converts as it does at the origin", "[maps][environment]") {
  test::TempDir dir;
  const Environment home = house_at(dir, {});
  REQUIRE(home.topology);
  struct Case {
    const char* what;
    test::House spec;
  };
  // 1e6 m in metres, and 1000 m in millimetres: coordinates around 1e6 either way.
  const Case cases[] = {{"1e6 m", {.offset_m = 1e6}},
                        {"1e6 mm", {.units_per_m = 1000.0, .insunits = 4, .offset_m = 1000.0}}};
  for (const auto& c : cases) {
    INFO(c.what);
    const Environment far = house_at(dir, c.spec);
    const double offset = c.spec.offset_m;
    CHECK(far.polygons.min_corner().x == Approx(offset).margin(1e-6));
    CHECK(far.polygons.max_corner().y == Approx(offset + test::kHouseHeight).margin(1e-6));
    // Measured at 1e6 m: the area's shoelace sum cancels to 3e-7 of the area, and the grid's
    // rounded x_min/y_min may add one column or row; the free cells are the same.
    CHECK(far.polygons.free_area() == Approx(home.polygons.free_area()).epsilon(1e-6));
    CHECK(std::abs(far.grid.width() - home.grid.width()) <= 1);
    CHECK(std::abs(far.grid.height() - home.grid.height()) <= 1);
    CHECK(far.grid.free_cell_count() == home.grid.free_cell_count());
    REQUIRE(far.topology);
    CHECK(far.topology->regions().size() == home.topology->regions().size());
  }
}
