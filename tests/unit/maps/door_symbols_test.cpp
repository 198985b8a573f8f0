#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/polygon_map.h"
#include "hycar/maps/topo_map.h"
#include "support/region_graph.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;
using V = DxfWriter::Vertex;

namespace {

// Two 4 x 3 m rooms side by side in single-line walls, the partition at x 4 drawn unbroken from
// floor to ceiling, as hal9k's plan draws every wall. The door, 0.8 m wide at y 1.0 .. 1.8, is
// marked by what `mark` draws over the partition.
template <class Mark>
PolygonMap two_rooms(Mark&& mark, const DxfOptions& o = {}) {
  test::TempDir dir;
  DxfWriter w(6);
  w.polyline("WALL", {V{0, 0}, V{8, 0}, V{8, 3}, V{0, 3}}, true);
  w.line("WALL", 4, 0, 4, 3);
  mark(w);
  w.save(dir.file("plan.dxf"));
  return PolygonMap::from_drawing(read_dxf(dir.file("plan.dxf"), o), o);
}

// A door drawn ajar, as hand drawings do: hinged at (4, 1.0), closed along the wall to (4, 1.8),
// open by `degrees` into the west room, its leaf drawn from the hinge to the arc's open end.
void ajar_door(DxfWriter& w, double degrees) {
  const double open = (90.0 + degrees) * std::numbers::pi / 180.0;
  w.arc("WALL", 4, 1.0, 0.8, 90, 90 + degrees);
  w.line("WALL", 4, 1.0, 4 + 0.8 * std::cos(open), 1.0 + 0.8 * std::sin(open));
}

// Jamb ticks across the partition at both ends of the doorway.
void ticks(DxfWriter& w) {
  for (double y : {1.0, 1.8})
    w.line("WALL", 3.95, y, 4.05, y);
}

}  // namespace

TEST_CASE("a door drawn ajar over an unbroken wall cuts the wall and joins the rooms",
          "[maps][doors]") {
  const PolygonMap map = two_rooms([](DxfWriter& w) {
    ajar_door(w, 20);
    ticks(w);
  });
  REQUIRE(map.free_space().size() == 1);  // one free space: the rooms are joined
  CHECK(map.is_free({4.0, 1.4}));         // in the doorway
  CHECK_FALSE(map.is_free({4.0, 0.5}));   // the wall below it stands
  CHECK_FALSE(map.is_free({4.0, 2.4}));   // and above
  // Neither the arc nor the leaf is a wall: the floor beside the hinge is free.
  CHECK(map.is_free({3.6, 1.1}));
  const auto& doors = map.doors();
  CHECK(std::count_if(doors.begin(), doors.end(), [](const Door& d) {
          return d.from_swing_arc && std::abs(d.opening.length() - 0.8) < 0.01;
        }) == 1);
}

TEST_CASE("two jamb ticks across a wall a door's width apart mark a doorway", "[maps][doors]") {
  const PolygonMap map = two_rooms(ticks);
  REQUIRE(map.free_space().size() == 1);
  CHECK(map.is_free({4.0, 1.4}));
  CHECK_FALSE(map.is_free({4.0, 0.5}));
}

TEST_CASE("a wall line with no door symbol over it stays whole", "[maps][doors]") {
  // A short line across the wall, alone, is no doorway; nor is an arc without a leaf whose
  // ends are off the wall.
  const PolygonMap map = two_rooms([](DxfWriter& w) {
    w.line("WALL", 3.95, 1.0, 4.05, 1.0);
    w.arc("WALL", 2.0, 1.5, 0.8, 10, 40);
  });
  CHECK(map.free_space().size() == 2);
  CHECK_FALSE(map.is_free({4.0, 1.4}));
}

TEST_CASE("an arc ajar with no leaf, hinged on the wall and closed along it, is a door",
          "[maps][doors]") {
  const PolygonMap map = two_rooms([](DxfWriter& w) { w.arc("WALL", 4, 1.0, 0.8, 90, 110); });
  REQUIRE(map.free_space().size() == 1);
  CHECK(map.is_free({4.0, 1.4}));
}

TEST_CASE("a double door drawn ajar over an unbroken wall opens its full width", "[maps][doors]") {
  // Two 0.8 m leaves hinged at y 0.6 and 2.2, meeting at 1.4.
  const PolygonMap map = two_rooms([](DxfWriter& w) {
    w.arc("WALL", 4, 0.6, 0.8, 90, 110);
    w.line("WALL", 4, 0.6, 4 + 0.8 * std::cos(110 * std::numbers::pi / 180),
           0.6 + 0.8 * std::sin(110 * std::numbers::pi / 180));
    w.arc("WALL", 4, 2.2, 0.8, 250, 270);
    w.line("WALL", 4, 2.2, 4 + 0.8 * std::cos(250 * std::numbers::pi / 180),
           2.2 + 0.8 * std::sin(250 * std::numbers::pi / 180));
  });
  REQUIRE(map.free_space().size() == 1);
  for (double y : {0.8, 1.4, 2.0})
    CHECK(map.is_free({4.0, y}));
}

TEST_CASE("a door-long stroke across a wall, touching nothing else, marks a doorway",
          "[maps][doors]") {
  // Estate_Connect's door markers: a 1 m line square across the wall, its ends in the rooms.
  const PolygonMap map = two_rooms([](DxfWriter& w) { w.line("WALL", 3.5, 1.4, 4.5, 1.4); });
  REQUIRE(map.free_space().size() == 1);
  CHECK(map.is_free({4.0, 1.4}));
  CHECK_FALSE(map.is_free({4.0, 0.5}));
}

TEST_CASE(
    "a doorway cut through a wall two room outlines both draw is one door, shut to the "
    "outside",
    "[maps][doors]") {
  // One closed outline per room and one for the building, as Estate_Connect draws them: the
  // east room's outline and the building's share the wall x = 8, and a stroke across it marks
  // the front door. The doorway to the outside is shut, so the rooms are the building's.
  test::TempDir dir;
  DxfWriter w(6);
  w.polyline("WALL", {V{0, 0}, V{8, 0}, V{8, 3}, V{0, 3}}, true);
  w.polyline("WALL", {V{0, 0}, V{4, 0}, V{4, 3}, V{0, 3}}, true);
  w.polyline("WALL", {V{4, 0}, V{8, 0}, V{8, 3}, V{4, 3}}, true);
  w.line("WALL", 3.5, 1.4, 4.5, 1.4);
  w.line("WALL", 7.5, 1.4, 8.5, 1.4);
  w.save(dir.file("plan.dxf"));
  const DxfOptions o;
  const PolygonMap map = PolygonMap::from_drawing(read_dxf(dir.file("plan.dxf"), o), o);
  REQUIRE(map.free_space().size() == 1);
  CHECK(map.free_area() == Approx(7.9 * 2.9 - 0.1 * 2.9).epsilon(0.01));
  const auto& doors = map.doors();
  CHECK(std::count_if(doors.begin(), doors.end(), [](const Door& d) {
          return d.from_wall_gap && std::abs(d.opening.point1.x - 8.0) < 0.01;
        }) == 1);
}

TEST_CASE("piers drawn as closed outlines are solid, and the gaps between them doorways",
          "[maps][doors]") {
  // A 12 x 6 m hall split by a row of three piers 0.8 m thick, as the Hôtel-Dieu draws its
  // walls: one closed polyline each, with 1 m doorways between them. The hall's walls are lines:
  // an outline drawn closed around the piers would make them the inner rings of its wall.
  test::TempDir dir;
  DxfWriter w(6);
  w.polyline("WALL", {V{0, 0}, V{12, 0}, V{12, 6}, V{0, 6}, V{0, 0}}, false);
  for (const auto& [x0, x1] : {std::pair{0.0, 3.5}, {4.5, 7.5}, {8.5, 12.0}})
    w.polyline("WALL", {V{x0, 2.6}, V{x1, 2.6}, V{x1, 3.4}, V{x0, 3.4}}, true);
  w.save(dir.file("piers.dxf"));
  const DxfOptions o;
  const PolygonMap map = PolygonMap::from_drawing(read_dxf(dir.file("piers.dxf"), o), o);
  CHECK_FALSE(map.is_free({2.0, 3.0}));  // inside a pier
  CHECK_FALSE(map.is_free({6.0, 3.0}));
  CHECK(map.is_free({4.0, 3.0}));  // a doorway
  REQUIRE(map.free_space().size() == 1);
  CHECK(map.free_area() == Approx(11.9 * 5.9 - 0.8 * (10 - 0.05 * 2)).epsilon(0.01));
  const auto& doors = map.doors();
  CHECK(std::count_if(doors.begin(), doors.end(), [](const Door& d) {
          return d.from_wall_gap && std::abs(d.opening.length() - 1.0) < 0.02;
        }) == 2);
}
