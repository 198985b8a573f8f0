#include <catch2/catch.hpp>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/polygon_map.h"
#include "support/blueprints.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;

namespace {

PolygonMap polygon_map_of(const std::filesystem::path& p, const DxfOptions& o) {
  return PolygonMap::from_drawing(read_dxf(p, o), o);
}

DxfOptions centerline_options() {
  DxfOptions o;
  o.centerline_layers = {"CENTER"};
  o.wall_thickness = 0.1;
  return o;
}

}  // namespace

TEST_CASE("a blueprint with known rooms gives their free area", "[maps][polygon]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("rooms.dxf"), {});
  const PolygonMap map = polygon_map_of(dir.file("rooms.dxf"), {});
  REQUIRE(map.free_space().size() == 1);  // the doorway joins the rooms
  CHECK(map.free_area() == Approx(test::kTwoRoomsFreeArea).epsilon(0.01));
  CHECK(map.is_free({1.0, 0.8}));
  CHECK(map.is_free({2.15, 0.9}));        // in the doorway
  CHECK_FALSE(map.is_free({2.15, 0.3}));  // inside the partition wall
  CHECK_FALSE(map.is_free({0.05, 0.8}));  // inside the outer wall
  CHECK(map.doors().size() == 1);
  CHECK(map.labels().size() == 2);
}

TEST_CASE("centre-line and outline walls give the same free space", "[maps][polygon]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("outline.dxf"), {});
  test::write_two_rooms(dir.file("center.dxf"), {.walls = test::WallStyle::Centerline});
  const PolygonMap outline = polygon_map_of(dir.file("outline.dxf"), {});
  const PolygonMap center = polygon_map_of(dir.file("center.dxf"), centerline_options());
  CHECK(center.free_area() == Approx(outline.free_area()).epsilon(0.01));

  // Same cells free, but for a rim of boundary cells.
  GridOptions g;
  g.resolution = 0.01;
  g.margin = 0.0;
  const GridMap a = GridMap::rasterize(outline, g);
  const GridMap b = GridMap::rasterize(center, g);
  REQUIRE(a.width() == b.width());
  REQUIRE(a.height() == b.height());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.cell_count(); ++i)
    differ += a.free_cells()[i] != b.free_cells()[i];
  CHECK(static_cast<double>(differ) < 0.01 * static_cast<double>(a.free_cell_count()));
}

TEST_CASE("ends that stop just short of a wall are joined", "[maps][polygon]") {
  test::TempDir dir;
  DxfWriter w(4);  // mm
  // A 3 x 2 m room of four single lines, each corner left open by 3 mm.
  w.line("WALLS", 0, 0, 2997, 0);
  w.line("WALLS", 3000, 3, 3000, 2000);
  w.line("WALLS", 2998, 2000, 0, 2000);
  w.line("WALLS", 0, 1997, 0, 0);
  w.polyline("WALLS", {{-150, -150}, {3150, -150}, {3150, 2150}, {-150, 2150}}, true);
  w.save(dir.file("gaps.dxf"));
  DxfOptions o;
  o.snap_tolerance = 0.005;
  CHECK(polygon_map_of(dir.file("gaps.dxf"), o).free_area() == Approx(6.0).epsilon(0.005));
  o.snap_tolerance = 0.0;
  // Without snapping the gaps leak: the wall band and the room merge into one wide area.
  CHECK(polygon_map_of(dir.file("gaps.dxf"), o).free_area() > 6.5);
}

TEST_CASE("a partition outline stopping just short of a wall still divides the rooms",
          "[maps][polygon]") {
  test::TempDir dir;
  DxfWriter w(4);  // mm
  // A 6 x 3 m room, its wall drawn as the two faces, split by a 150 mm partition drawn as the
  // closed outline of its body, which stops 3 mm short of the north face (as in office.dxf).
  w.polyline("WALLS", {{0, 0}, {6000, 0}, {6000, 3000}, {0, 3000}}, true);
  w.polyline("WALLS", {{-150, -150}, {6150, -150}, {6150, 3150}, {-150, 3150}}, true);
  w.polyline("WALLS", {{2925, 0}, {3075, 0}, {3075, 2997}, {2925, 2997}}, true);
  w.save(dir.file("partition.dxf"));
  DxfOptions o;
  o.snap_tolerance = 0.005;
  const PolygonMap snapped = polygon_map_of(dir.file("partition.dxf"), o);
  CHECK(snapped.free_space().size() == 2);
  CHECK(snapped.free_area() == Approx(2 * 2.925 * 3.0).epsilon(0.001));
  o.snap_tolerance = 0.0;
  // Without it the 3 mm channel joins them into one free piece.
  CHECK(polygon_map_of(dir.file("partition.dxf"), o).free_space().size() == 1);
}

TEST_CASE("door swing arcs can be taken as doorways", "[maps][polygon]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("swing.dxf"), {.door = test::DoorStyle::SwingArc});
  DxfOptions doors;
  doors.arcs_are_doors = true;
  const PolygonMap with_doors = polygon_map_of(dir.file("swing.dxf"), doors);
  REQUIRE(with_doors.doors().size() == 1);
  CHECK(with_doors.doors()[0].from_swing_arc);
  const auto& opening = with_doors.doors()[0].opening;
  CHECK(opening.length() == Approx(test::kTwoRoomsDoorWidth).margin(1e-9));
  CHECK(with_doors.free_space().size() == 1);
  CHECK(with_doors.free_area() == Approx(test::kTwoRoomsFreeArea).epsilon(0.01));

  DxfOptions walls;
  walls.arcs_are_doors = false;
  const PolygonMap swing_as_wall = polygon_map_of(dir.file("swing.dxf"), walls);
  // Plain linework now: a line on an outline layer has no thickness, so free space is the same,
  // but no doorway is known any more.
  CHECK(swing_as_wall.doors().empty());
  CHECK(swing_as_wall.free_area() == Approx(with_doors.free_area()).epsilon(1e-6));
}

TEST_CASE("obstacle outlines are cut out of free space", "[maps][polygon]") {
  test::TempDir dir;
  DxfWriter w(6);
  using V = DxfWriter::Vertex;
  w.polyline("WALLS", {V{0, 0}, V{4, 0}, V{4, 4}, V{0, 4}}, true);
  w.polyline("WALLS", {V{-0.1, -0.1}, V{4.1, -0.1}, V{4.1, 4.1}, V{-0.1, 4.1}}, true);
  // A counter of four separate lines and a round tank.
  w.line("A-EQPM", 1, 1, 2, 1);
  w.line("A-EQPM", 2, 1, 2, 1.5);
  w.line("A-EQPM", 2, 1.5, 1, 1.5);
  w.line("A-EQPM", 1, 1.5, 1, 1);
  w.circle("A-EQPM", 3, 3, 0.5);
  w.save(dir.file("equipment.dxf"));
  const PolygonMap map = polygon_map_of(dir.file("equipment.dxf"), {});
  CHECK(map.free_area() == Approx(16.0 - 0.5 - 3.14159265 * 0.25).epsilon(0.002));
  CHECK_FALSE(map.is_free({1.5, 1.25}));
  CHECK_FALSE(map.is_free({3.0, 3.0}));
  CHECK(map.is_free({3.0, 1.0}));
}

TEST_CASE("furniture is left out of the map unless obstacle_layers names it", "[maps][polygon]") {
  test::TempDir dir;
  DxfWriter w(6);
  using V = DxfWriter::Vertex;
  w.polyline("WALLS", {V{0, 0}, V{4, 0}, V{4, 4}, V{0, 4}}, true);
  w.polyline("WALLS", {V{-0.1, -0.1}, V{4.1, -0.1}, V{4.1, 4.1}, V{-0.1, 4.1}}, true);
  w.polyline("A-FURN", {V{1, 1}, V{2, 1}, V{2, 1.5}, V{1, 1.5}}, true);
  w.save(dir.file("furniture.dxf"));
  const PolygonMap left_out = polygon_map_of(dir.file("furniture.dxf"), {});
  CHECK(left_out.free_area() == Approx(16.0).epsilon(1e-6));
  CHECK(left_out.is_free({1.5, 1.25}));
  DxfOptions mapped;
  mapped.obstacle_layers = {"A-FURN*"};
  const PolygonMap kept = polygon_map_of(dir.file("furniture.dxf"), mapped);
  CHECK(kept.free_area() == Approx(15.5).epsilon(1e-6));
  CHECK_FALSE(kept.is_free({1.5, 1.25}));
}

TEST_CASE("fittings drawn on the walls' layer do not make a small room a wall", "[maps][polygon]") {
  // A 1.0 x 1.6 m WC inside 0.1 m double-line walls, its door a gap, with a pan and a basin
  // drawn as closed outlines on the walls' layer (oliland draws its WC fittings so). Counted
  // with the fittings' outlines, its width (twice the area over the perimeter) would be
  // 2 (1.6 - 0.4) / (5.2 + 3.6) = 0.27 m, under max_wall_thickness: a wall's body.
  test::TempDir dir;
  DxfWriter w(6);
  using V = DxfWriter::Vertex;
  w.polyline("WALLS", {V{0.4, 0}, V{0, 0}, V{0, 1.6}, V{1.0, 1.6}, V{1.0, 0}, V{0.9, 0}}, false);
  w.polyline("WALLS",
             {V{0.4, -0.1}, V{-0.1, -0.1}, V{-0.1, 1.7}, V{1.1, 1.7}, V{1.1, -0.1}, V{0.9, -0.1}},
             false);
  w.polyline("WALLS", {V{0.1, 1.0}, V{0.5, 1.0}, V{0.5, 1.5}, V{0.1, 1.5}}, true);  // pan
  w.polyline("WALLS", {V{0.5, 0.2}, V{0.9, 0.2}, V{0.9, 0.7}, V{0.5, 0.7}}, true);  // basin
  w.save(dir.file("wc.dxf"));
  DxfOptions o;
  const PolygonMap map = polygon_map_of(dir.file("wc.dxf"), o);
  CHECK(map.is_free({0.25, 0.5}));
  CHECK(map.is_free({0.75, 1.3}));
  CHECK_FALSE(map.is_free({0.3, 1.25}));  // in the pan
  CHECK_FALSE(map.is_free({0.7, 0.45}));  // in the basin
  CHECK(map.free_area() == Approx(1.6 - 0.4).margin(0.05));
  // A ring of wall still is one: the hole it holds is larger than its body.
  CHECK_FALSE(map.is_free({-0.05, 0.8}));
}
