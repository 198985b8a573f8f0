#include <catch2/catch.hpp>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/polygon_map.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;
using V = DxfWriter::Vertex;

namespace {

// A 12 x 6 m hall whose walls are piers 0.6 m thick with 1 m gaps between them all round, as the
// Hôtel-Dieu's facade is drawn (the gaps too wide apart for the walls to close the hall), and
// `outline` on a layer named OUTLINE of no role, if given.
PolygonMap hall(const std::vector<V>& outline) {
  test::TempDir dir;
  DxfWriter w(6);
  for (double x0 : {0.0, 4.0, 8.0}) {
    w.polyline("WALL", {V{x0, 0}, V{x0 + 3, 0}, V{x0 + 3, 0.6}, V{x0, 0.6}}, true);
    w.polyline("WALL", {V{x0, 5.4}, V{x0 + 3, 5.4}, V{x0 + 3, 6}, V{x0, 6}}, true);
  }
  for (double x0 : {0.0, 11.4}) {
    // Each end wall: two piers with a gap of 1 m between them; the corners are piers above.
    w.polyline("WALL", {V{x0, 1.6}, V{x0 + 0.6, 1.6}, V{x0 + 0.6, 4.4}, V{x0, 4.4}}, true);
  }
  // Corner piers that close the gaps of the end walls beside the corners.
  w.polyline("WALL", {V{11, 0}, V{12, 0}, V{12, 0.6}, V{11, 0.6}}, true);
  w.polyline("WALL", {V{11, 5.4}, V{12, 5.4}, V{12, 6}, V{11, 6}}, true);
  if (!outline.empty())
    w.polyline("OUTLINE", outline, true);
  w.save(dir.file("hall.dxf"));
  const DxfOptions o;
  return PolygonMap::from_drawing(read_dxf(dir.file("hall.dxf"), o), o);
}

}  // namespace

TEST_CASE("a closed outline hugging the piers closes the building", "[maps][outline]") {
  const PolygonMap map = hall({V{0, 0}, V{12, 0}, V{12, 6}, V{0, 6}});
  CHECK(map.is_free({6.0, 3.0}));         // the hall
  CHECK_FALSE(map.is_free({1.5, 0.3}));   // a pier
  CHECK(map.free_area() > 12 * 6 * 0.7);  // the hall, less its piers and the outline's line
  CHECK(map.free_area() < 12 * 6 * 0.85);
}

TEST_CASE("an outline off the walls (a roof, a plot) does not close the building",
          "[maps][outline]") {
  // The roof's eaves 0.6 m outside the piers: within the walls' extent give or take 1 m, but
  // none of its corners on a wall.
  const auto roof = [] { return hall({V{-0.6, -0.6}, V{12.6, -0.6}, V{12.6, 6.6}, V{-0.6, 6.6}}); };
  // The hall then opens onto the outside through the gaps between the piers: the walls alone
  // enclose nothing, and the conversion says so rather than take the roof for a wall.
  CHECK_THROWS_WITH(roof(), Catch::Contains("enclose no free space"));
  CHECK_THROWS_WITH(hall({}), Catch::Contains("enclose no free space"));
}
