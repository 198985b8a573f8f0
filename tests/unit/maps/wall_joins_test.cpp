#include <catch2/catch.hpp>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/wall_joins.h"

using namespace hycar::maps;
using mrpt::math::TPoint2D;

namespace {

Path line(double x0, double y0, double x1, double y1) {
  return {{TPoint2D{x0, y0}, TPoint2D{x1, y1}}, false, "WALL"};
}

}  // namespace

TEST_CASE("a centre-line that stops at the face of the wall it meets is joined to that wall",
          "[maps][gaps]") {
  // The south wall's line at y 0.15; the west wall's line stops 0.15 short of it, at the face
  // of the 0.3 m wall it meets, and 0.2 short of the north one.
  std::vector<Path> lines{line(0, 0.15, 10, 0.15), line(0, 4.2, 10, 4.2), line(0.15, 0.3, 0.15, 4)};
  const DxfOptions o;
  join_centre_line_ends(lines, 0, o);
  const auto& west = lines[2].points;
  CHECK(west.front().x == Approx(0.15));
  CHECK(west.front().y == Approx(0.15 - o.snap_tolerance * 1.01 / 2));
  CHECK(west.back().y == Approx(4.2 + o.snap_tolerance * 1.01 / 2));
  // The lines met are not moved.
  CHECK(lines[0].points.front().x == 0);
  CHECK(lines[0].points.back().x == 10);
}

TEST_CASE("a centre-line is not joined across a doorway, a missed T or to faces", "[maps][gaps]") {
  const DxfOptions o;
  SECTION("the far side of a doorway in line with it") {
    std::vector<Path> lines{line(0, 0, 1.5, 0), line(1.65, 0, 3, 0)};
    join_centre_line_ends(lines, 0, o);
    CHECK(lines[0].points.back().x == 1.5);
    CHECK(lines[1].points.front().x == 1.65);
  }
  SECTION("a wall farther than door_min_width ahead") {
    std::vector<Path> lines{line(0, 0, 10, 0), line(5, 0.31, 5, 3)};
    join_centre_line_ends(lines, 0, o);
    CHECK(lines[1].points.front().y == 0.31);
  }
  SECTION("an end already on a wall line") {
    std::vector<Path> lines{line(0, 0, 10, 0), line(5, 0, 5, 3), line(4, 3.1, 6, 3.1)};
    join_centre_line_ends(lines, 1, o);
    CHECK(lines[1].points.front().y == 0);
    CHECK(lines[1].points.back().y > 3.1);  // the other end, 0.1 short of a line, is joined
  }
  SECTION("faces of double-line walls (before first_centre) stay as drawn") {
    std::vector<Path> lines{line(0, 0, 10, 0), line(5, 0.2, 5, 3)};
    join_centre_line_ends(lines, 2, o);
    CHECK(lines[1].points.front().y == 0.2);
  }
}
