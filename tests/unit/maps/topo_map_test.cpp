#include <catch2/catch.hpp>

#include "hycar/config/config_file.h"

#include <cmath>
#include <set>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/polygon_map.h"
#include "hycar/maps/topo_map.h"
#include "support/blueprints.h"
#include "support/region_graph.h"
#include "support/temp_dir.h"

using namespace hycar;
using namespace hycar::maps;

namespace {

struct Built {
  PolygonMap polygons;
  GridMap grid;
  TopoMap topo;
};

Built build_maps(const std::filesystem::path& dxf, const std::string& decomposition = "convex",
                 double robot_radius = 0.05, DxfOptions dxf_options = {}, double tolerance = 0.05,
                 double min_area = 0.05) {
  Built b;
  b.polygons = PolygonMap::from_drawing(read_dxf(dxf, dxf_options), dxf_options);
  GridOptions g;
  g.resolution = 0.01;
  g.robot_radius = robot_radius;
  b.grid = GridMap::rasterize(b.polygons, g);
  // Through the schema, as a scenario file would give it.
  TopoOptions t = TopoOptions::schema().load(
      hycar::config::ConfigFile::from_text("[topology]\ndecomposition = " + decomposition + "\n"));
  t.convexity_tolerance = tolerance;
  t.min_region_area = min_area;
  b.topo = TopoMap::build(b.polygons, b.grid, t);
  return b;
}

const Region& by_label(const TopoMap& t, const std::string& label) {
  for (const auto& r : t.regions()) {
    if (r.label == label)
      return r;
  }
  FAIL("no region labelled " << label);
  return t.regions().front();
}

bool connected(const TopoMap& t) {
  return test::all_reached(t, [](const RegionEdge&) { return true; });
}

}  // namespace

TEST_CASE("known rooms give their regions, adjacency and portal width", "[maps][topo]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("rooms.dxf"), {});
  for (const char* mode : {"rooms", "convex"}) {
    INFO("decomposition " << mode);
    const Built b = build_maps(dir.file("rooms.dxf"), mode);
    REQUIRE(b.topo.regions().size() == 2);
    const Region& a = by_label(b.topo, "Room A");
    const Region& r = by_label(b.topo, "Room B");
    CHECK(a.area == Approx(3.04).epsilon(0.01));
    CHECK(r.area == Approx(3.04).epsilon(0.01));
    REQUIRE(b.topo.edges().size() == 1);
    const RegionEdge& e = b.topo.edges().front();
    CHECK(std::set<int>{e.from, e.to} == std::set<int>{a.id, r.id});
    REQUIRE(e.portals.size() == 1);
    const Portal& p = e.portals.front();
    CHECK(p.width == Approx(test::kTwoRoomsDoorWidth).margin(0.005));
    CHECK(p.door);
    CHECK(p.traversable);
    const double mx = (p.segment.point1.x + p.segment.point2.x) / 2;
    const double my = (p.segment.point1.y + p.segment.point2.y) / 2;
    CHECK(mx == Approx(2.15).margin(1e-6));
    CHECK(my == Approx(0.9).margin(1e-6));
    const double expected = std::hypot(a.centroid.x - mx, a.centroid.y - my) +
                            std::hypot(r.centroid.x - mx, r.centroid.y - my);
    CHECK(e.weight == Approx(expected));
  }
}

TEST_CASE("portals narrower than the robot are flagged", "[maps][topo]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("rooms.dxf"), {});
  const Built b = build_maps(dir.file("rooms.dxf"), "rooms", 0.45);  // 0.9 m robot, 0.8 m door
  REQUIRE(b.topo.edges().size() == 1);
  CHECK_FALSE(b.topo.edges().front().portals.front().traversable);
  CHECK_FALSE(b.topo.edges().front().traversable);
}

TEST_CASE("every free cell belongs to exactly one region", "[maps][topo]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("rooms.dxf"), {});
  const Built b = build_maps(dir.file("rooms.dxf"), "convex", 0.05, {}, 0.0, 0.0);
  CHECK(b.topo.regions().size() > 2);
  std::size_t owned = 0;
  for (int cy = 0; cy < b.grid.height(); ++cy) {
    for (int cx = 0; cx < b.grid.width(); ++cx) {
      const int id = b.topo.region_of_cell(b.grid.index(cx, cy));
      if (b.grid.is_free(cx, cy)) {
        REQUIRE(id >= 0);
        REQUIRE(id < static_cast<int>(b.topo.regions().size()));
        ++owned;
      } else {
        REQUIRE(id == -1);
      }
    }
  }
  CHECK(owned == b.grid.free_cell_count());
  std::size_t counted = 0;
  for (const auto& r : b.topo.regions())
    counted += r.cell_count;
  CHECK(counted == owned);
  const int at = b.topo.region_at({1.0, 0.8}, b.grid);
  REQUIRE(at >= 0);
  CHECK(b.topo.regions()[static_cast<std::size_t>(at)].label.rfind("Room A #", 0) == 0);
  CHECK(b.topo.region_at({0.05, 0.8}, b.grid) == -1);
}

TEST_CASE("convexity tolerance keeps a doorway notch inside its room", "[maps][topo]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("rooms.dxf"), {});
  // Strictly convex parts must split each room where the doorway notch meets it.
  const Built strict = build_maps(dir.file("rooms.dxf"), "convex", 0.05, {}, 0.0, 0.0);
  CHECK(strict.topo.regions().size() > 2);
  CHECK(connected(strict.topo));
  // With no tolerance, small parts folded back make the rooms whole again.
  const Built folded = build_maps(dir.file("rooms.dxf"), "convex", 0.05, {}, 0.0, 0.05);
  CHECK(folded.topo.regions().size() == 2);
  // And with nothing folded back, the tolerance alone does: the notch is shallower than it.
  const Built tolerated = build_maps(dir.file("rooms.dxf"), "convex", 0.05, {}, 0.05, 0.0);
  CHECK(tolerated.topo.regions().size() == 2);
  CHECK(connected(tolerated.topo));
  // A tolerance below the notch's depth leaves the cut.
  const Built too_small = build_maps(dir.file("rooms.dxf"), "convex", 0.05, {}, 0.001, 0.0);
  CHECK(too_small.topo.regions().size() > 2);
}

TEST_CASE("an L-shaped room is cut at its reflex corner in convex mode", "[maps][topo]") {
  test::TempDir dir;
  DxfWriter w(6);
  using V = DxfWriter::Vertex;
  w.polyline("WALLS", {V{0, 0}, V{3, 0}, V{3, 1}, V{1, 1}, V{1, 3}, V{0, 3}}, true);
  w.polyline("WALLS",
             {V{-0.1, -0.1}, V{3.1, -0.1}, V{3.1, 1.1}, V{1.1, 1.1}, V{1.1, 3.1}, V{-0.1, 3.1}},
             true);
  w.text("LABELS", 0.5, 0.5, 0.1, "Hall");
  w.save(dir.file("ell.dxf"));
  const Built rooms = build_maps(dir.file("ell.dxf"), "rooms");
  REQUIRE(rooms.topo.regions().size() == 1);
  CHECK(rooms.topo.regions().front().label == "Hall");
  CHECK(rooms.topo.edges().empty());

  const Built convex = build_maps(dir.file("ell.dxf"), "convex");
  REQUIRE(convex.topo.regions().size() == 2);
  CHECK(convex.topo.regions()[0].label.rfind("Hall #", 0) == 0);
  REQUIRE(convex.topo.edges().size() == 1);
  const Portal& p = convex.topo.edges().front().portals.front();
  CHECK_FALSE(p.door);
  // The shortest diagonal from the reflex corner: to the outer corner at the origin.
  CHECK(p.width == Approx(std::sqrt(2.0)).margin(1e-6));
}

TEST_CASE("closed outlines on a region layer delimit rooms", "[maps][topo]") {
  test::TempDir dir;
  DxfWriter w(6);
  using V = DxfWriter::Vertex;
  w.polyline("WALLS", {V{0, 0}, V{6, 0}, V{6, 2}, V{0, 2}}, true);
  w.polyline("WALLS", {V{-0.1, -0.1}, V{6.1, -0.1}, V{6.1, 2.1}, V{-0.1, 2.1}}, true);
  w.polyline("REGIONS", {V{0, 0}, V{2, 0}, V{2, 2}, V{0, 2}}, true);
  w.text("LABELS", 1, 1, 0.1, "Reading corner");
  w.text("LABELS", 4, 1, 0.1, "Open hall");
  w.save(dir.file("outlined.dxf"));
  const Built b = build_maps(dir.file("outlined.dxf"), "rooms");
  REQUIRE(b.topo.regions().size() == 2);
  CHECK(by_label(b.topo, "Reading corner").area == Approx(4.0).epsilon(1e-6));
  CHECK(by_label(b.topo, "Open hall").area == Approx(8.0).epsilon(1e-6));
  REQUIRE(b.topo.edges().size() == 1);
  CHECK(b.topo.edges().front().portals.front().width == Approx(2.0));
}

TEST_CASE("door swing arcs give door portals, or none when arcs are walls", "[maps][topo]") {
  test::TempDir dir;
  test::write_two_rooms(dir.file("swing.dxf"), {.door = test::DoorStyle::SwingArc});
  const Built doors = build_maps(dir.file("swing.dxf"), "rooms");
  REQUIRE(doors.topo.regions().size() == 2);
  REQUIRE(doors.topo.edges().size() == 1);
  CHECK(doors.topo.edges().front().portals.front().door);
  CHECK(doors.topo.edges().front().portals.front().width == Approx(0.8).margin(0.005));

  DxfOptions no_doors;
  no_doors.arcs_are_doors = false;
  const Built merged = build_maps(dir.file("swing.dxf"), "rooms", 0.05, no_doors);
  CHECK(merged.topo.regions().size() == 1);
  CHECK(merged.topo.edges().empty());
}

TEST_CASE("the Trinity arena has its four rooms joined to the hallways by 46 cm doors",
          "[maps][topo]") {
  const std::filesystem::path dxf = std::filesystem::path(HYCAR_SOURCE_DIR) / "maps/trinity.dxf";
  const Built b = build_maps(dxf);
  CHECK(b.polygons.free_space().size() == 1);
  for (const char* room : {"Room 1", "Room 2", "Room 3", "Room 4"}) {
    INFO(room);
    const Region& r = by_label(b.topo, room);
    CHECK(r.area > 0.3);
    int doors = 0;
    for (const auto& e : b.topo.edges()) {
      if (e.from != r.id && e.to != r.id)
        continue;
      for (const auto& p : e.portals) {
        if (!p.door)
          continue;
        ++doors;
        CHECK(p.width == Approx(0.46).margin(0.005));
        CHECK(p.traversable);
      }
    }
    CHECK(doors == 1);
  }
  CHECK(connected(b.topo));
  // 248 x 248 cm outside, 2 cm walls: the paper's 6.15 m² is the outside area.
  const auto lo = b.polygons.min_corner(), hi = b.polygons.max_corner();
  CHECK((hi.x - lo.x) * (hi.y - lo.y) == Approx(6.15).epsilon(0.001));
}

TEST_CASE("building the topology twice gives the same regions", "[maps][topo]") {
  const std::filesystem::path dxf = std::filesystem::path(HYCAR_SOURCE_DIR) / "maps/trinity.dxf";
  const Built a = build_maps(dxf);
  const Built b = build_maps(dxf);
  REQUIRE(a.topo.regions().size() == b.topo.regions().size());
  for (std::size_t i = 0; i < a.topo.regions().size(); ++i) {
    CHECK(a.topo.regions()[i].label == b.topo.regions()[i].label);
    CHECK(a.topo.regions()[i].polygon == b.topo.regions()[i].polygon);
  }
  CHECK(a.topo.cell_regions() == b.topo.cell_regions());
}
