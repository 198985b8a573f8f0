// How walls are read where real plans draw them loosely: a partition on a layer of no name, a
// partition that meets a slanted front, a partition that stops in open floor.

#include <catch2/catch.hpp>

#include <cmath>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/polygon_map.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;

namespace {

using V = DxfWriter::Vertex;

// A 6 x 4 m room inside 0.1 m walls on WALLS, everything turned by `degrees` about the origin.
struct TurnedRoom {
  double c, s;
  explicit TurnedRoom(double degrees)
      : c(std::cos(degrees * M_PI / 180)), s(std::sin(degrees * M_PI / 180)) {}
  V at(double x, double y) const { return {c * x - s * y, s * x + c * y}; }
  mrpt::math::TPoint2D point(double x, double y) const {
    const V v = at(x, y);
    return {v.x, v.y};
  }
  void walls(DxfWriter& w) const {
    w.polyline("WALLS", {at(0, 0), at(6, 0), at(6, 4), at(0, 4)}, true);
    w.polyline("WALLS", {at(-0.1, -0.1), at(6.1, -0.1), at(6.1, 4.1), at(-0.1, 4.1)}, true);
  }
  // A line of the partition at x, from the bottom face up to `top`.
  void partition_face(DxfWriter& w, const std::string& layer, double x, double top) const {
    const V a = at(x, 0), b = at(x, top);
    w.line(layer, a.x, a.y, b.x, b.y);
  }
};

PolygonMap wall_reading_map(const std::filesystem::path& p, DxfDrawing* drawing = nullptr) {
  const DxfOptions o;
  DxfDrawing d = read_dxf(p, o);
  PolygonMap map = PolygonMap::from_drawing(d, o);
  if (drawing)
    *drawing = std::move(d);
  return map;
}

}  // namespace

TEST_CASE("a partition drawn on a layer no name explains joins the walls", "[maps][walls]") {
  test::TempDir dir;
  DxfWriter w(6);
  const TurnedRoom room(0);
  room.walls(w);
  room.partition_face(w, "Layer 1", 2.95, 4);
  room.partition_face(w, "Layer 1", 3.05, 4);
  // Loose lines in the middle of the room, on a layer of their own: no wall.
  w.line("Layer 2", 1, 1, 1.5, 1.2);
  w.line("Layer 2", 4, 1, 4.4, 2);
  w.save(dir.file("layer1.dxf"));
  DxfDrawing d;
  const PolygonMap map = wall_reading_map(dir.file("layer1.dxf"), &d);
  CHECK(map.free_space().size() == 2);
  CHECK_FALSE(map.is_free({3.0, 2.0}));
  for (const LayerRole& r : d.layer_roles) {
    INFO(r.describe());
    if (r.layer == "Layer 1") {
      CHECK(r.geometry == GeometryRole::Wall);
      CHECK(r.source == RoleSource::Content);
    }
    if (r.layer == "Layer 2")
      CHECK(r.geometry == GeometryRole::Unassigned);
  }
}

TEST_CASE("a partition up to a slanted front parts the rooms in exact arithmetic",
          "[maps][walls]") {
  // Turned, the corners of the partition's outline lie on the faces only to a rounding.
  for (const double degrees : {17.0, 33.0, 71.0}) {
    INFO(degrees << " degrees");
    test::TempDir dir;
    DxfWriter w(6);
    const TurnedRoom room(degrees);
    room.walls(w);
    w.polyline("WALLS", {room.at(2.95, 0), room.at(3.05, 0), room.at(3.05, 4), room.at(2.95, 4)},
               true);
    w.save(dir.file("turned.dxf"));
    const PolygonMap map = wall_reading_map(dir.file("turned.dxf"));
    CHECK(map.free_space().size() == 2);
    CHECK(map.free_area() == Approx(24.0 - 0.4).epsilon(1e-6));
    CHECK_FALSE(map.is_free(room.point(3.0, 2.0)));
  }
}

TEST_CASE("a partition that stops in open floor is wall up to its end", "[maps][walls]") {
  for (const double degrees : {0.0, 17.0}) {
    INFO(degrees << " degrees");
    test::TempDir dir;
    DxfWriter w(6);
    const TurnedRoom room(degrees);
    room.walls(w);
    room.partition_face(w, "WALLS", 2.95, 2.5);
    room.partition_face(w, "WALLS", 3.05, 2.5);
    w.save(dir.file("stub.dxf"));
    const PolygonMap map = wall_reading_map(dir.file("stub.dxf"));
    CHECK(map.free_space().size() == 1);
    // The free end is lengthened by snap_tolerance, as every dangling end is.
    CHECK(map.free_area() == Approx(24.0 - 0.25 - 0.1 * 0.005).epsilon(1e-6));
    CHECK_FALSE(map.is_free(room.point(3.0, 1.0)));
    CHECK(map.is_free(room.point(3.0, 3.0)));
  }
}
