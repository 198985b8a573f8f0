// The corpus of real-style plans (tests/data/plans/, drawn by tools/make_plans.cpp), converted at
// default settings with no config, against what tests/data/plans/manifest.json says each holds.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "hycar/maps/environment.h"
#include "support/paths.h"

using namespace hycar::maps;
namespace fs = std::filesystem;

namespace {

nlohmann::json manifest_entry(const std::string& file) {
  std::ifstream in(hycar::test::kTestPlansDir / "manifest.json");
  REQUIRE(in);
  const auto manifest = nlohmann::json::parse(in);
  for (const auto& plan : manifest.at("plans")) {
    if (plan.at("file") == file)
      return plan;
  }
  FAIL("no plan " << file << " in manifest.json");
  return {};
}

// Regions reachable from `from` through traversable edges.
std::set<int> reachable(const TopoMap& topo, int from) {
  std::set<int> seen{from};
  std::vector<int> todo{from};
  while (!todo.empty()) {
    const int r = todo.back();
    todo.pop_back();
    for (const RegionEdge& e : topo.edges()) {
      if (!e.traversable || (e.from != r && e.to != r))
        continue;
      const int other = e.from == r ? e.to : e.from;
      if (seen.insert(other).second)
        todo.push_back(other);
    }
  }
  return seen;
}

void check_plan(const std::string& file) {
  const nlohmann::json plan = manifest_entry(file);
  INFO(file << ": " << plan.at("kind").get<std::string>());
  const Environment env = Environment::build(hycar::test::kTestPlansDir / file, MapsConfig{}, true);
  const TopoMap& topo = *env.topology;

  const auto lo = env.polygons.min_corner(), hi = env.polygons.max_corner();
  const double width = plan.at("width_m"), height = plan.at("height_m");
  CHECK(std::abs((hi.x - lo.x) - width) <= 0.05 * width);
  CHECK(std::abs((hi.y - lo.y) - height) <= 0.05 * height);

  // Free space is the interior: the rooms and doorways, not the outside or the walls.
  const double free_area = plan.at("free_area_m2");
  CHECK(env.polygons.free_area() == Approx(free_area).epsilon(0.10));

  const auto& rooms = plan.at("rooms");
  CHECK(topo.regions().size() >= rooms.size());
  std::map<std::string, int> region_of;
  std::set<int> distinct_rooms;
  for (const auto& room : rooms) {
    const std::string label = room.at("label");
    const mrpt::math::TPoint2D p{room.at("at")[0], room.at("at")[1]};
    const int id = topo.region_at(p, env.grid);
    INFO(label);
    REQUIRE(id >= 0);
    const Region& region = topo.regions()[static_cast<std::size_t>(id)];
    CHECK(region.label.rfind(label, 0) == 0);
    distinct_rooms.insert(region.room);
    region_of[label] = id;
  }
  // Interior walls are kept: each labelled room is a room of its own.
  CHECK(distinct_rooms.size() == rooms.size());

  const auto& connected = plan.at("connected");
  const std::set<int> from_first = reachable(topo, region_of.at(connected.at(0)));
  for (const auto& label : connected) {
    INFO("reach " << label.get<std::string>());
    CHECK(from_first.count(region_of.at(label)) == 1);
  }
}

}  // namespace

// Layer roles, units and code pages: these convert with what hycar has today.
TEST_CASE("corpus: everything on layer 0", "[corpus]") {
  check_plan("layer0.dxf");
}
TEST_CASE("corpus: German layer names in Latin-1", "[corpus]") {
  check_plan("german.dxf");
}
TEST_CASE("corpus: Shift-JIS layer names in an R12 file without units", "[corpus]") {
  check_plan("shiftjis-r12.dxf");
}
TEST_CASE("corpus: millimetres without $INSUNITS", "[corpus]") {
  check_plan("mm-no-insunits.dxf");
}
TEST_CASE("corpus: residential construction drawing with dozens of layers", "[corpus]") {
  check_plan("residential.dxf");
}

TEST_CASE("corpus: doorways as bare gaps", "[corpus]") {
  check_plan("gaps-bare.dxf");
}
TEST_CASE("corpus: double-line walls in inches with an open entrance", "[corpus]") {
  check_plan("inches-open-entrance.dxf");
}

// Single-line walls that stop at the other wall's face, swings drawn on the wall layer with no
// jamb lines, and room outlines along the walls (issue 13).
TEST_CASE("corpus: single-line walls", "[corpus]") {
  check_plan("single-line.dxf");
}
TEST_CASE("corpus: rooms as closed polylines with single-line walls", "[corpus]") {
  check_plan("room-outlines.dxf");
}
TEST_CASE("corpus: doorways as gaps with swing arcs", "[corpus]") {
  check_plan("gaps-with-arcs.dxf");
}
TEST_CASE("corpus: a garage door and a patio opening wider than a door", "[corpus]") {
  check_plan("garage.dxf");
}

TEST_CASE("corpus: every plan in the manifest has a test case and its file", "[corpus]") {
  std::ifstream in(hycar::test::kTestPlansDir / "manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  CHECK(manifest.at("plans").size() == 11);
  for (const auto& plan : manifest.at("plans")) {
    INFO(plan.at("file").get<std::string>());
    CHECK(fs::exists(hycar::test::kTestPlansDir / plan.at("file").get<std::string>()));
  }
}
