// How wall lines of different kinds meet: mixed double- and single-line layers, single lines
// that stop at a wall's face, and swings in gaps between open faces.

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

// Double-line outer walls (0.3 m, closed outlines) on one layer, single-line partitions on
// another: a 10 x 6 m flat inside, three rooms, the partitions' gaps 0.9 m wide. The east
// partition ends 0.9 m short of the middle of the north one: no doorway, but a T missed.
void write_mixed(const std::filesystem::path& path) {
  DxfWriter w(6);
  w.polyline("WALL-EXT", {V{-0.3, -0.3}, V{10.3, -0.3}, V{10.3, 6.3}, V{-0.3, 6.3}}, true);
  w.polyline("WALL-EXT", {V{0, 0}, V{10, 0}, V{10, 6}, V{0, 6}}, true);
  w.line("WALL-INT", 5, 0, 5, 2.0);
  w.line("WALL-INT", 5, 2.9, 5, 6);
  w.line("WALL-INT", 5, 3.5, 7, 3.5);
  w.line("WALL-INT", 7.9, 3.5, 10, 3.5);
  w.line("WALL-INT", 7.5, 0, 7.5, 2.6);
  w.save(path);
}

}  // namespace

TEST_CASE("a drawing may mix double-line and single-line wall layers", "[maps][gaps]") {
  test::TempDir dir;
  write_mixed(dir.file("mixed.dxf"));
  const PlanViews plan(dir.file("mixed.dxf"));
  CHECK(plan.style_of("WALL-EXT") == WallStyle::Double);
  CHECK(plan.style_of("WALL-INT") == WallStyle::Single);
  // The west room, the north-east room and the south-east area; the T missed at x 7.5 leaves
  // the south-east one room.
  CHECK(plan.gap_doors() == 2);
  REQUIRE(plan.topo.regions().size() == 3);
  CHECK(plan.connected_through_doors());
  // Partition bodies inside the flat; the one at y 3.5 starts in the body of the one at x 5.
  const double bodies = 0.1 * (2.05 + 3.15) + 0.1 * (2.0 + 2.15) + 0.1 * 2.65;
  CHECK(plan.polygons.free_area() == Approx(60.0 - bodies).epsilon(0.002));
  CHECK(plan.polygons.max_corner().x - plan.polygons.min_corner().x == Approx(10.6));
}

namespace {

// An 8 x 4 m house in single lines as many plans draw it: each wall's line stops at the face of
// the 0.3 m wall it meets, half that wall short of its line. A partition at x 4 stops at the
// faces too, with a 0.9 m doorway (y 1.5 .. 2.4).
void write_single_lines_to_faces(const std::filesystem::path& path) {
  DxfWriter w(6);
  w.line("WALL", 0, 0.15, 8, 0.15);
  w.line("WALL", 0, 3.85, 8, 3.85);
  w.line("WALL", 0.15, 0.3, 0.15, 3.7);
  w.line("WALL", 7.85, 0.3, 7.85, 3.7);
  w.line("WALL", 4, 0.3, 4, 1.5);
  w.line("WALL", 4, 2.4, 4, 3.7);
  w.text("LABEL", 2, 2, 0.2, "West");
  w.text("LABEL", 6, 2, 0.2, "East");
  w.save(path);
}

}  // namespace

TEST_CASE("single-line walls that stop at the face of the wall they meet close their rooms",
          "[maps][gaps]") {
  const PlanViews plan = drawn(write_single_lines_to_faces);
  CHECK(plan.style_of("WALL") == WallStyle::Single);
  // Inside the 0.1 m bodies of the outer lines (7.6 x 3.6 m), less the partition's pieces,
  // which now reach the outer lines.
  const double partition = 0.1 * ((1.55 - 0.2) + (3.8 - 2.35));
  CHECK(plan.polygons.free_area() == Approx(7.6 * 3.6 - partition).epsilon(0.002));
  CHECK_FALSE(plan.polygons.is_free({0.15, 0.2}));  // the corner is wall
  CHECK(plan.gap_doors() == 1);
  REQUIRE(plan.topo.regions().size() == 2);
  CHECK(plan.connected_through_doors());
}

namespace {

// Two rooms west and east of a double-line partition (faces x 4 and 4.15) inside 0.3 m outer
// walls, with two doorways whose faces stop open, no jamb lines, and a swing on the wall layer
// in each: the south one hinged on the west face, the north one on the east face. The plan is
// a block inserted turned by `angle_deg`.
void write_open_face_swings(const std::filesystem::path& path, double angle_deg = 0) {
  DxfWriter w(6);
  w.begin_block("PLAN", 0, 0);
  w.polyline("WALL", {V{0, 0}, V{8, 0}, V{8, 4}, V{0, 4}}, true);
  w.polyline("WALL", {V{-0.3, -0.3}, V{8.3, -0.3}, V{8.3, 4.3}, V{-0.3, 4.3}}, true);
  for (double x : {4.0, 4.15}) {
    w.line("WALL", x, 0, x, 0.6);
    w.line("WALL", x, 1.5, x, 2.4);
    w.line("WALL", x, 3.3, x, 4);
  }
  w.arc("WALL", 4.0, 0.6, 0.9, 90, 180);
  w.arc("WALL", 4.15, 3.3, 0.9, 270, 360);
  w.text("LABEL", 2, 2, 0.2, "West");
  w.text("LABEL", 6, 2, 0.2, "East");
  w.end_block();
  w.insert("WALL", "PLAN", 0, 0, 1, 1, angle_deg);
  w.save(path);
}

}  // namespace

// Open, the body between the doorways was a channel from the east side of the south door to
// the west side of the north one, and the two rooms were one. Turned, each door's ends lay beside
// the wall lines by rounding unless moved onto the corners of the free space, and such a crack
// joined the rooms too.
TEST_CASE("swings in gaps between open wall faces part the rooms, at any angle", "[maps][gaps]") {
  const double angle = GENERATE(0.0, 20.0);
  INFO("turned by " << angle << " degrees");
  const PlanViews plan =
      drawn([&](const std::filesystem::path& p) { write_open_face_swings(p, angle); });
  CHECK(plan.style_of("WALL") == WallStyle::Double);
  CHECK(std::count_if(plan.polygons.doors().begin(), plan.polygons.doors().end(),
                      [](const Door& d) { return d.from_swing_arc; }) == 2);
  const double a = angle * 3.14159265358979323846 / 180;
  const auto turned = [&](double x, double y) {
    return mrpt::math::TPoint2D{x * std::cos(a) - y * std::sin(a),
                                x * std::sin(a) + y * std::cos(a)};
  };
  CHECK_FALSE(plan.polygons.is_free(turned(4.075, 1.95)));  // in the body between the doorways
  // The partition's body, its four open ends lengthened by snap_tolerance before they are capped.
  const double body = 0.15 * (0.6 + 0.9 + 0.7 + 4 * DxfOptions{}.snap_tolerance);
  CHECK(plan.polygons.free_area() == Approx(32.0 - body).epsilon(1e-6));
  REQUIRE(plan.topo.regions().size() == 2);
  CHECK(plan.topo.regions()[0].room != plan.topo.regions()[1].room);
  CHECK(plan.connected_through_doors());
}
