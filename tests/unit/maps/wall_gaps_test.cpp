#include <catch2/catch.hpp>

#include <cmath>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/polygon_map.h"
#include "hycar/maps/topo_map.h"
#include "support/plan_views.h"
#include "support/region_graph.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;
using V = DxfWriter::Vertex;
using hycar::test::drawn;
using hycar::test::PlanViews;

namespace {

// Three rooms of 4 x 3 m in a row, drawn with one line per wall (metres): the partitions at
// x 4 and 8 stop `gap` short of each other around y 1.0 .. 1.0 + gap.
void write_single_line_row(const std::filesystem::path& path, double gap, bool swing = false) {
  DxfWriter w(6);
  w.polyline("WALL", {V{0, 0}, V{12, 0}, V{12, 3}, V{0, 3}}, true);
  for (double x : {4.0, 8.0}) {
    w.line("WALL", x, 0, x, 1.0);
    w.line("WALL", x, 1.0 + gap, x, 3);
  }
  if (swing) {
    // Hinged at the lower wall end of the first partition, the leaf open into the first room.
    w.arc("WALL", 4, 1.0, gap, 90, 180);
    w.line("WALL", 4, 1.0, 4 - gap, 1.0);
  }
  w.text("LABEL", 2, 2, 0.2, "West");
  w.text("LABEL", 6, 2, 0.2, "Middle");
  w.text("LABEL", 10, 2, 0.2, "East");
  w.save(path);
}

// Rooms of a 12 x 3 m row inside 0.1 m thick single-line walls, less the two partition pieces
// that stand in it (each 0.1 m wide, 2.1 m of it inside the rooms once the body runs 5 cm past
// the wall ends).
constexpr double kRowFreeArea = 11.9 * 2.9 - 2 * 0.1 * 2.1;

}  // namespace

TEST_CASE("single-line walls are centre-lines and their gaps doors between the rooms",
          "[maps][gaps]") {
  test::TempDir dir;
  write_single_line_row(dir.file("row.dxf"), 0.9);
  const PlanViews plan(dir.file("row.dxf"));
  CHECK(plan.style_of("WALL") == WallStyle::Single);
  CHECK(plan.polygons.free_area() == Approx(kRowFreeArea).epsilon(0.002));
  CHECK(plan.polygons.max_corner().x - plan.polygons.min_corner().x == Approx(12.1));
  CHECK(plan.gap_doors() == 2);
  REQUIRE(plan.topo.regions().size() == 3);
  for (const auto& r : plan.topo.regions())
    CHECK(r.area == Approx(kRowFreeArea / 3).epsilon(0.03));
  CHECK(plan.topo.edges().size() == 2);
  CHECK(plan.connected_through_doors());
  CHECK_FALSE(plan.polygons.is_free({4.0, 0.5}));  // in the partition body
  CHECK(plan.polygons.is_free({4.0, 1.45}));       // in the doorway
}

TEST_CASE("rooms along a corridor open onto it through gaps in one wall line", "[maps][gaps]") {
  test::TempDir dir;
  DxfWriter w(6);
  // A 12 x 5 m floor: a corridor along the south (y 0 .. 2), three rooms north of it; the
  // corridor wall runs on past every doorway, in line with it, one line per room.
  w.polyline("WALL", {V{0, 0}, V{12, 0}, V{12, 5}, V{0, 5}}, true);
  for (double x : {0.0, 4.0, 8.0}) {
    w.line("WALL", x, 2, x + 1.5, 2);
    w.line("WALL", x + 2.4, 2, x + 4, 2);
  }
  w.line("WALL", 4, 2, 4, 5);
  w.line("WALL", 8, 2, 8, 5);
  w.save(dir.file("corridor.dxf"));
  const PlanViews plan(dir.file("corridor.dxf"));
  CHECK(plan.gap_doors() == 3);
  CHECK(plan.topo.regions().size() == 4);
  CHECK(plan.topo.edges().size() == 3);
  CHECK(plan.connected_through_doors());
}

TEST_CASE("a gap wider than max_opening_width between rooms stays an opening", "[maps][gaps]") {
  test::TempDir dir;
  write_single_line_row(dir.file("wide.dxf"), 1.9);
  DxfOptions o;
  o.door_max_width = 1.5;
  o.max_opening_width = 1.5;
  const PlanViews plan(dir.file("wide.dxf"), o);
  CHECK(plan.gap_doors() == 0);
  CHECK(plan.polygons.doors().empty());
  // One room: nothing separates the three parts of the row.
  CHECK(plan.topo.regions().size() == 1);
  CHECK(plan.polygons.free_space().size() == 1);
}

namespace {

// The row of write_single_line_row, with 0.9 m doorways, and an opening `entrance` wide in the
// south wall of the east room (x 8.5 .. 8.5 + entrance): a garage door. The whole drawing is
// turned by `degrees` about the origin.
void write_row_with_entrance(const std::filesystem::path& path, double entrance,
                             double degrees = 0) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  auto at = [&](double x, double y) { return V{x * c - y * s, x * s + y * c}; };
  DxfWriter w(6);
  w.polyline("WALL", {at(8.5 + entrance, 0), at(12, 0), at(12, 3), at(0, 3), at(0, 0), at(8.5, 0)},
             false);
  for (double x : {4.0, 8.0}) {
    w.polyline("WALL", {at(x, 0), at(x, 1.0)}, false);
    w.polyline("WALL", {at(x, 1.9), at(x, 3)}, false);
  }
  w.save(path);
}

}  // namespace

TEST_CASE("a gap wider than door_max_width between rooms is a wide doorway", "[maps][gaps]") {
  test::TempDir dir;
  write_single_line_row(dir.file("wide.dxf"), 1.9);
  DxfOptions o;
  o.door_max_width = 1.5;
  const PlanViews plan(dir.file("wide.dxf"), o);
  REQUIRE(plan.gap_doors() == 2);
  for (const Door& d : plan.polygons.doors())
    CHECK(d.wide);
  CHECK(plan.topo.regions().size() == 3);
  CHECK(plan.connected_through_doors());
}

TEST_CASE("an opening to the outside wider than a door is closed, a door of the building",
          "[maps][gaps]") {
  test::TempDir dir;
  write_row_with_entrance(dir.file("garage.dxf"), 3.0);
  const PlanViews plan(dir.file("garage.dxf"));
  CHECK_FALSE(plan.polygons.is_free({10, -0.5}));  // outside the entrance
  CHECK(plan.polygons.is_free({10, 0.02}));        // on its inner half
  // Closed at the wall's centre-line: the rooms, and the entrance's inner half, 2.9 m (the gap
  // less the bodies running 5 cm past the wall ends) by 5 cm.
  CHECK(plan.polygons.free_area() == Approx(kRowFreeArea + 2.9 * 0.05).epsilon(0.002));
  REQUIRE(plan.topo.regions().size() == 3);
  CHECK(plan.connected_through_doors());
  // The two doorways and the entrance, which is the door of the east room to the outside.
  REQUIRE(plan.gap_doors() == 3);
  const auto wide = std::find_if(plan.polygons.doors().begin(), plan.polygons.doors().end(),
                                 [](const Door& d) { return d.wide; });
  REQUIRE(wide != plan.polygons.doors().end());
  CHECK(std::count_if(plan.polygons.doors().begin(), plan.polygons.doors().end(),
                      [](const Door& d) { return d.wide; }) == 1);
  // Between the wall ends, each lengthened by snap_tolerance.
  CHECK(wide->opening.length() == Approx(3.0).margin(0.011));
  CHECK(wide->opening.point1.y == Approx(0));

  // Wider than max_opening_width it is left open: the east room is part of the outside.
  DxfOptions narrow;
  narrow.max_opening_width = 2.5;
  const PlanViews open(dir.file("garage.dxf"), narrow);
  CHECK_FALSE(open.polygons.is_free({10, 1.5}));
  CHECK(open.topo.regions().size() == 2);
  CHECK(open.gap_doors() == 2);
}

TEST_CASE("a wide gap closed across a wall drawn at an angle leaves no sliver of a region",
          "[maps][gaps]") {
  // Turned, the line across the gap (exact) and the free space's boundary along it (rounded to
  // doubles) no longer coincide: at most of these angles they left a region of no area along
  // the door.
  for (double degrees : {6.0, 12.0, 21.0, 39.0, 45.0, 75.0}) {
    INFO(degrees << " degrees");
    test::TempDir dir;
    write_row_with_entrance(dir.file("turned.dxf"), 3.0, degrees);
    const PlanViews plan(dir.file("turned.dxf"));
    CHECK(plan.gap_doors() == 3);
    CHECK(plan.topo.regions().size() == 3);
    for (const auto& r : plan.topo.regions())
      CHECK(r.area == Approx(kRowFreeArea / 3).epsilon(0.03));
    CHECK(plan.connected_through_doors());
  }
}

TEST_CASE("a front door drawn open does not make the doorways between rooms exterior",
          "[maps][gaps]") {
  // The garage plan of the corpus: double-line walls, the front door and the doorways swings in
  // gaps. With the front door's gap open, the building's inside is joined to the outside. The
  // doorways must stay doorways between rooms, not be shut as if they opened onto it.
  const PlanViews plan(std::filesystem::path(HYCAR_TEST_DATA_DIR) / "plans" / "garage.dxf");
  CHECK_FALSE(plan.polygons.is_free({1.45, -0.5}));  // outside the front door
  CHECK_FALSE(plan.polygons.is_free({7.3, -0.5}));   // outside the garage door
  CHECK_FALSE(plan.polygons.is_free({4.2, 8.5}));    // outside the patio opening
  REQUIRE(plan.topo.regions().size() == 3);
  CHECK(plan.topo.edges().size() == 3);
  CHECK(plan.connected_through_doors());
}

TEST_CASE("a swing arc in a wall gap gives one door, not two", "[maps][gaps]") {
  test::TempDir dir;
  write_single_line_row(dir.file("swing.dxf"), 0.9, true);
  const PlanViews plan(dir.file("swing.dxf"));
  // The swing door and the second partition's gap.
  REQUIRE(plan.polygons.doors().size() == 2);
  CHECK(plan.gap_doors() == 1);
  const auto swings = std::count_if(plan.polygons.doors().begin(), plan.polygons.doors().end(),
                                    [](const Door& d) { return d.from_swing_arc; });
  CHECK(swings == 1);
  CHECK(plan.topo.regions().size() == 3);
  CHECK(plan.connected_through_doors());
}

TEST_CASE("wall_style double keeps single lines as faces without thickness", "[maps][gaps]") {
  test::TempDir dir;
  write_single_line_row(dir.file("row.dxf"), 0.9);
  DxfOptions o = DxfOptions::schema().load(
      config::ConfigFile::from_text("[dxf]\nwall_style = double\n", "double.ini"));
  const PlanViews plan(dir.file("row.dxf"), o);
  CHECK(plan.style_of("WALL") == WallStyle::Double);
  // Today's reading of such a plan: lines without thickness, and a lone face end is no wall
  // end, so the rooms run into each other.
  CHECK(plan.polygons.free_area() == Approx(36.0).epsilon(1e-6));
  CHECK(plan.gap_doors() == 0);
  CHECK(plan.topo.regions().size() == 1);
}

TEST_CASE("wall_style is one of its choices", "[maps][gaps]") {
  CHECK_THROWS_AS(DxfOptions::schema().load(
                      config::ConfigFile::from_text("[dxf]\nwall_style = dotted\n", "bad.ini")),
                  InputError);
}

namespace {

// A 480 x 360 in building (40 x 30 ft) in inches, with 6 in double-line outer walls and a
// 36 in entrance in the south wall closed by jambs, cut at x 240 by a 4.5 in partition of two
// closed outlines with a 36 in doorway (y 150 .. 186) between them. With `glazing` set, the
// north wall has a 48 in window (x 300 .. 348): jambs, and two panes on that layer. With
// `swing`, the entrance has a door hinged at its west jamb, drawn open into the building.
void write_open_entrance(const std::filesystem::path& path, const std::string& glazing = {},
                         bool swing = false) {
  DxfWriter w(1);
  const double W = 480, H = 360, t = 6;
  for (double y : {0.0, t}) {
    const double x0 = y, x1 = W - y, y1 = H - y;  // this face's corners
    if (glazing.empty()) {
      w.polyline("A-WALL", {V{100, y}, V{x0, y}, V{x0, y1}, V{x1, y1}, V{x1, y}, V{136, y}}, false);
      continue;
    }
    w.polyline("A-WALL", {V{100, y}, V{x0, y}, V{x0, y1}, V{300, y1}}, false);
    w.polyline("A-WALL", {V{348, y1}, V{x1, y1}, V{x1, y}, V{136, y}}, false);
  }
  w.line("A-WALL", 100, 0, 100, t);
  w.line("A-WALL", 136, 0, 136, t);
  if (swing) {
    w.arc("A-WALL", 100, t, 36, 0, 90);
    w.line("A-WALL", 100, t, 100, t + 36);
  }
  if (!glazing.empty()) {
    w.line("A-WALL", 300, H, 300, H - t);
    w.line("A-WALL", 348, H, 348, H - t);
    w.line(glazing, 300, H - 2, 348, H - 2);
    w.line(glazing, 300, H - 4, 348, H - 4);
  }
  w.polyline("A-WALL", {V{237.75, t}, V{242.25, t}, V{242.25, 150}, V{237.75, 150}}, true);
  w.polyline("A-WALL", {V{237.75, 186}, V{242.25, 186}, V{242.25, H - t}, V{237.75, H - t}}, true);
  w.text("A-ANNO", 100, 200, 10, "Shop");
  w.text("A-ANNO", 360, 200, 10, "Store");
  w.save(path);
}

constexpr double kInch = 0.0254;
// Inside the outer walls, less the partition: 468 x 348 in less 4.5 x (348 - 36) in, and the
// entrance's inner half, 36 x 3 in.
constexpr double kShopFreeArea = (468.0 * 348.0 - 4.5 * 312.0 + 36.0 * 3.0) * kInch * kInch;

}  // namespace

TEST_CASE("an open entrance in double-line walls in inches does not empty the building",
          "[maps][gaps]") {
  test::TempDir dir;
  write_open_entrance(dir.file("shop.dxf"));
  const PlanViews plan(dir.file("shop.dxf"));
  CHECK(plan.style_of("A-WALL") == WallStyle::Double);
  CHECK(plan.polygons.max_corner().x - plan.polygons.min_corner().x ==
        Approx(480 * kInch).epsilon(1e-6));
  CHECK(plan.polygons.free_area() == Approx(kShopFreeArea).epsilon(0.002));
  CHECK_FALSE(plan.polygons.is_free({118 * kInch, -10 * kInch}));  // outside the entrance
  CHECK_FALSE(plan.polygons.is_free({-1, -1}));
  CHECK(plan.polygons.is_free({118 * kInch, 4 * kInch}));  // on the entrance's inner half
  // The entrance and the inner doorway.
  CHECK(plan.gap_doors() == 2);
  REQUIRE(plan.topo.regions().size() == 2);
  CHECK(plan.connected_through_doors());
}

TEST_CASE("without the gaps closed the open entrance would leave no free space", "[maps][gaps]") {
  test::TempDir dir;
  write_open_entrance(dir.file("shop.dxf"));
  DxfOptions o;
  o.door_max_width = 0.5;  // the 0.91 m entrance is no door now, nor an entrance
  o.max_opening_width = 0.5;
  o.open_side_share = 0;  // nor closed as a side the walls leave open
  CHECK_THROWS_WITH(PlanViews(dir.file("shop.dxf"), o),
                    Catch::Contains("the walls enclose no free space"));
}

TEST_CASE("an entrance with a door swing is closed once and one door", "[maps][gaps]") {
  test::TempDir dir;
  write_open_entrance(dir.file("swing.dxf"), {}, true);
  const PlanViews plan(dir.file("swing.dxf"));
  CHECK(plan.polygons.free_area() == Approx(kShopFreeArea).epsilon(0.002));
  CHECK_FALSE(plan.polygons.is_free({118 * kInch, -10 * kInch}));
  REQUIRE(plan.polygons.doors().size() == 2);
  CHECK(plan.gap_doors() == 1);  // the inner doorway; the entrance is the swing's
  CHECK(plan.topo.regions().size() == 2);
}

TEST_CASE("a window's opening is no doorway", "[maps][gaps]") {
  test::TempDir dir;
  write_open_entrance(dir.file("window.dxf"), "FENSTER");
  DxfOptions o;
  o.wall_layers = {"A-WALL", "FENSTER"};
  const PlanViews plan(dir.file("window.dxf"), o);
  CHECK(plan.gap_doors() == 2);  // the entrance and the inner doorway only
  CHECK_FALSE(plan.polygons.is_free({324 * kInch, 357 * kInch}));  // between the panes
  CHECK(plan.polygons.free_area() == Approx(kShopFreeArea).epsilon(0.002));
}
