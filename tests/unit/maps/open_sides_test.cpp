#include <catch2/catch.hpp>

#include <cmath>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/open_sides.h"
#include "hycar/maps/polygon_map.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;
using V = DxfWriter::Vertex;

namespace {

// A 30 x 20 m floor whose walls stop short of its north-east corner, as a plan of half a
// building stops where the sheet does: the north wall ends at x = 25, the east wall at y = 16.
std::vector<TSegment2D> open_corner() {
  return {{{0, 0}, {30, 0}}, {{30, 0}, {30, 16}}, {{25, 20}, {0, 20}}, {{0, 20}, {0, 0}}};
}

double total_length(const std::vector<TSegment2D>& sides) {
  double sum = 0;
  for (const auto& s : sides)
    sum += s.length();
  return sum;
}

// oliland's lobby: a 33 x 20 m floor open to the east between the lobby's east wall, which ends
// at (30, 7), and an office's south wall above it, which runs on east to x = 33. The short way
// across is the 5 m up x = 30; the disc stops at the 5.8 m diagonal from the lobby wall's end
// to the office wall's end. With `column`, the lobby wall ends in a 0.6 m column, as there.
std::vector<TSegment2D> lobby_wedge(bool column) {
  std::vector<TSegment2D> walls = {{{0, 0}, {30, 0}},   {{30, 0}, {30, 7}},   {{0, 0}, {0, 20}},
                                   {{0, 20}, {33, 20}}, {{33, 20}, {33, 12}}, {{33, 12}, {20, 12}}};
  if (column) {
    walls.push_back({{29.7, 7}, {30.3, 7}});
    walls.push_back({{30.3, 7}, {30.3, 7.6}});
    walls.push_back({{30.3, 7.6}, {29.7, 7.6}});
    walls.push_back({{29.7, 7.6}, {29.7, 7}});
  }
  return walls;
}

TSegment2D turned(const TSegment2D& s, double angle) {
  auto turn = [&](const TPoint2D& p) {
    return TPoint2D{p.x * std::cos(angle) - p.y * std::sin(angle),
                    p.x * std::sin(angle) + p.y * std::cos(angle)};
  };
  return {turn(s.point1), turn(s.point2)};
}

}  // namespace

TEST_CASE("a closing that meets a wall at an acute angle comes back to the shortest line across",
          "[maps][open_sides]") {
  for (const bool column : {false, true}) {
    for (const double deg : {0.0, 17.0, 33.0}) {
      INFO("column " << column << ", turned " << deg << " degrees");
      const double a = deg * M_PI / 180;
      std::vector<TSegment2D> walls;
      for (const auto& w : lobby_wedge(column))
        walls.push_back(turned(w, a));
      const auto sides = open_sides(walls, 0.8, 0.33 * 20);
      REQUIRE_FALSE(sides.empty());
      // Up x = 30 (the column's side), from the lobby wall's end to the office wall: not out to
      // the office wall's end at x = 33.
      for (const auto& turned_side : sides) {
        const TSegment2D s = turned(turned_side, -a);
        for (const TPoint2D& p : {s.point1, s.point2}) {
          CHECK(p.x <= 30.3 + 1e-6);
          CHECK(p.x >= 29.7 - 1e-6);
        }
      }
      CHECK(total_length(sides) == Approx(column ? 4.4 : 5.0).margin(0.1));
    }
  }
}

TEST_CASE("the side the walls leave open is closed between their ends", "[maps][open_sides]") {
  const auto sides = open_sides(open_corner(), 0.8, 0.33 * 20);
  REQUIRE_FALSE(sides.empty());
  // The mouth from the north wall's end to the east wall, 6.4 m across.
  CHECK(total_length(sides) == Approx(std::hypot(5.0, 4.0)).margin(0.5));
  for (const auto& s : sides) {
    for (const TPoint2D& p : {s.point1, s.point2}) {
      CHECK(p.x >= 25 - 1e-9);
      CHECK(p.y >= 16 - 1e-9);
    }
  }
}

TEST_CASE("an opening wider than the widest side closed is left open", "[maps][open_sides]") {
  CHECK(open_sides(open_corner(), 0.8, 5.0).empty());
}

TEST_CASE("a stub of garden wall beside a closed facade closes nothing", "[maps][open_sides]") {
  // The corner between the stub and the facade is a recess: the disc does not reach into it,
  // but it is too small to be part of the building.
  auto walls = open_corner();
  walls[1] = {{30, 0}, {30, 20}};
  walls[2] = {{30, 20}, {0, 20}};
  walls.push_back({{30, 10}, {34, 13}});  // a garden wall, out from the facade
  CHECK(open_sides(walls, 0.8, 0.33 * 20).empty());
}

TEST_CASE("a plan with an open corner converts to its interior, with open_side_share = 0 not",
          "[maps][open_sides]") {
  test::TempDir dir;
  DxfWriter w(6);
  w.polyline("WALL", {V{25, 20}, V{0, 20}, V{0, 0}, V{30, 0}, V{30, 16}}, false);
  w.save(dir.file("open.dxf"));
  DxfOptions o;
  const PolygonMap map = PolygonMap::from_drawing(read_dxf(dir.file("open.dxf"), o), o);
  CHECK(map.is_free({15, 10}));
  CHECK(map.free_area() > 30 * 20 * 0.95);
  CHECK(map.free_area() < 30 * 20);
  REQUIRE(map.open_sides().size() >= 1);
  o.open_side_share = 0;
  CHECK_THROWS_WITH(PolygonMap::from_drawing(read_dxf(dir.file("open.dxf"), o), o),
                    Catch::Contains("enclose no free space"));
}

TEST_CASE("free space walled in only by a closed open side was outside: it is left out",
          "[maps][open_sides]") {
  // The open corner's plan, with a planter along the outside of its south wall: a 0.7 m strip
  // between the wall and a low wall, ending at x = 20 and open to the west, where the closing
  // crosses its mouth. Closed at both ends, it is a room with no door, and stays.
  test::TempDir dir;
  for (const bool open_mouth : {true, false}) {
    DxfWriter w(6);
    w.polyline("WALL", {V{25, 20}, V{0, 20}, V{0, 0}, V{30, 0}, V{30, 16}}, false);
    std::vector<V> planter = {V{0, -0.7}, V{20, -0.7}, V{20, 0}};
    if (!open_mouth)
      planter.insert(planter.begin(), V{0, 0});
    w.polyline("WALL", planter, false);
    w.save(dir.file("planter.dxf"));
    DxfOptions o;
    const PolygonMap map = PolygonMap::from_drawing(read_dxf(dir.file("planter.dxf"), o), o);
    INFO("planter open to the west: " << open_mouth);
    CHECK(map.is_free({15, 10}));
    CHECK(map.is_free({10, -0.35}) == !open_mouth);
  }
}
