// maps/office.dxf as maps/README.md describes it, converted with config/office.ini: its
// extent, its 66 named rooms each a room of its own with one 900 mm door into the corridors,
// and the corridors and lobby one room that reaches them all.
#include <catch2/catch.hpp>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/maps/environment.h"

using namespace hycar::maps;

namespace {

const Environment& office() {
  static const Environment env =
      Environment::build(std::filesystem::path(HYCAR_SOURCE_DIR) / "maps" / "office.dxf",
                         MapsConfig::load(hycar::config::ConfigFile::load(
                             std::filesystem::path(HYCAR_SOURCE_DIR) / "config" / "office.ini")),
                         true);
  return env;
}

// "Office 101 #2" -> "Office 101"; MTEXT paragraphs join with a space ("Meeting A 12 seats").
std::string room_name(const std::string& label) {
  const auto hash = label.rfind(" #");
  return hash == std::string::npos ? label : label.substr(0, hash);
}

std::vector<std::string> expected_rooms() {
  std::vector<std::string> names;
  const auto offices = [&](int from, int to) {
    for (int n = from; n <= to; ++n)
      names.push_back("Office " + std::to_string(n));
  };
  offices(101, 116);
  offices(121, 131);
  offices(141, 153);
  offices(161, 176);
  for (const char* n : {"Meeting A 12 seats", "Storage", "WC Men", "WC Women", "Copy / Print",
                        "Meeting B 12 seats", "Server", "Meeting C 12 seats", "Kitchen", "Archive"})
    names.emplace_back(n);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("office.dxf: 72 x 30.75 m outside", "[maps][office]") {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& path : office().drawing.walls) {
    for (const auto& p : path.points) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
  }
  CHECK(x0 == Approx(0).margin(1e-9));
  CHECK(y0 == Approx(0).margin(1e-9));
  CHECK(x1 == Approx(72.0));
  CHECK(y1 == Approx(30.75));
}

TEST_CASE("office.dxf: each of the 66 named rooms is a room of its own", "[maps][office]") {
  const TopoMap& topo = *office().topology;
  std::map<int, std::set<std::string>> names_of_room;
  for (const auto& r : topo.regions())
    names_of_room[r.room].insert(room_name(r.label));
  std::vector<std::string> named;
  int hallways = 0;
  for (const auto& [room, names] : names_of_room) {
    INFO("room " << room);
    if (names.count("Corridor")) {
      // The corridors and the lobby are open to each other.
      CHECK(names == std::set<std::string>{"Corridor", "Lobby Reception"});
      ++hallways;
      continue;
    }
    CHECK(names.size() == 1);
    named.insert(named.end(), names.begin(), names.end());
  }
  CHECK(hallways == 1);
  std::sort(named.begin(), named.end());
  CHECK(named == expected_rooms());
}

TEST_CASE("office.dxf: one 900 mm door per room, into the corridors, all reachable",
          "[maps][office]") {
  const TopoMap& topo = *office().topology;
  const auto& regions = topo.regions();
  const auto hallway_room = [&] {
    for (const auto& r : regions) {
      if (room_name(r.label) == "Corridor")
        return r.room;
    }
    return -1;
  }();
  REQUIRE(hallway_room >= 0);
  std::map<int, int> doors_of_room;
  std::vector<std::vector<int>> next(regions.size());
  for (const auto& e : topo.edges()) {
    for (const auto& p : e.portals) {
      if (!p.door)
        continue;
      CHECK(p.width == Approx(0.9).margin(1e-6));
      CHECK(p.traversable);
      const int a = regions[static_cast<std::size_t>(e.from)].room;
      const int b = regions[static_cast<std::size_t>(e.to)].room;
      // Every door joins a room to the corridors.
      CHECK(((a == hallway_room) != (b == hallway_room)));
      ++doors_of_room[a == hallway_room ? b : a];
    }
    if (e.traversable) {
      next[static_cast<std::size_t>(e.from)].push_back(e.to);
      next[static_cast<std::size_t>(e.to)].push_back(e.from);
    }
  }
  CHECK(doors_of_room.size() == 66);
  for (const auto& [room, doors] : doors_of_room) {
    INFO("room " << room);
    CHECK(doors == 1);
  }
  // Through traversable edges, every room is reached from the first region. Not every region:
  // slivers behind furniture, a few hundredths of a square metre, open only through gaps
  // narrower than the robot.
  std::vector<bool> seen(regions.size(), false);
  std::deque<int> queue{0};
  seen[0] = true;
  while (!queue.empty()) {
    const int r = queue.front();
    queue.pop_front();
    for (int n : next[static_cast<std::size_t>(r)]) {
      if (!seen[static_cast<std::size_t>(n)]) {
        seen[static_cast<std::size_t>(n)] = true;
        queue.push_back(n);
      }
    }
  }
  std::set<int> reached, rooms;
  for (const auto& r : regions) {
    rooms.insert(r.room);
    if (seen[static_cast<std::size_t>(r.id)])
      reached.insert(r.room);
  }
  CHECK(rooms.size() == 67);
  CHECK(reached == rooms);
}
