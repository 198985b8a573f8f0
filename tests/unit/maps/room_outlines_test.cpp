#include <catch2/catch.hpp>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/room_outlines.h"

using namespace hycar::maps;
using mrpt::math::TPoint2D;

namespace {

Path outline(double x0, double y0, double x1, double y1) {
  return {{TPoint2D{x0, y0}, TPoint2D{x1, y0}, TPoint2D{x1, y1}, TPoint2D{x0, y1}}, true, "ROOMS"};
}

// A 4 x 3 m room of free space.
std::vector<PolygonWithHoles> plain_room() {
  PolygonWithHoles p;
  p.outer = mrpt::math::TPolygon2D(4);
  p.outer[0] = {0, 0};
  p.outer[1] = {4, 0};
  p.outer[2] = {4, 3};
  p.outer[3] = {0, 3};
  return {p};
}

}  // namespace

TEST_CASE("a room outline along the walls is no cut", "[maps][topo]") {
  // Drawn 0.1 m inside the free space, where the walls' faces are when single-line walls are
  // given less thickness than drawn.
  CHECK(cutting_outlines({outline(0.1, 0.1, 3.9, 2.9)}, plain_room(), {}, 0.35).empty());
  // Outside the free space too, on the walls' centre-lines.
  CHECK(cutting_outlines({outline(-0.1, -0.1, 4.1, 3.1)}, plain_room(), {}, 0.35).empty());
}

TEST_CASE("a room outline across open floor is a cut", "[maps][topo]") {
  const auto kept = cutting_outlines({outline(0, 0, 2, 3)}, plain_room(), {}, 0.35);
  REQUIRE(kept.size() == 1);
  CHECK(kept.front().size() == 4);
  // Open polylines are no outlines.
  Path open = outline(0, 0, 2, 3);
  open.closed = false;
  CHECK(cutting_outlines({open}, plain_room(), {}, 0.35).empty());
}

TEST_CASE("a room outline along a door is no cut there", "[maps][topo]") {
  // The outline's north edge runs 1 m from the north wall, beside a door line across the room.
  const std::vector<Door> door{{{{0, 2.1}, {4, 2.1}}, false, true}};
  CHECK(cutting_outlines({outline(0.1, 0.1, 3.9, 2.0)}, plain_room(), door, 0.35).empty());
  CHECK(cutting_outlines({outline(0.1, 0.1, 3.9, 2.0)}, plain_room(), {}, 0.35).size() == 1);
}
