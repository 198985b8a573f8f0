#include "simrob3d/model_import.h"
#include "simrob3d/scenario.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/maps_config.h"
#include "hycar/maps/polygon_map.h"
#include "simrob3d/extrude_map.h"
#include "simrob3d/ring.h"
#include "support/blueprints.h"
#include "support/model_slicing.h"
#include "support/temp_dir.h"

using namespace hycar::test::slicing;
namespace fs = std::filesystem;

TEST_CASE("a blueprint extruded to every format slices back to its footprint",
          "[simulator][model]") {
  hycar::test::TempDir dir;
  const fs::path two_rooms = dir.file("rooms.dxf");
  hycar::test::write_two_rooms(two_rooms, {});
  const fs::path dxf = GENERATE(0, 1) == 0 ? kTrinityDxf : two_rooms;
  const std::string ext = GENERATE(as<std::string>{}, ".3ds", ".obj", ".dae", ".stl", ".ply");
  CAPTURE(dxf, ext);

  const auto map = blueprint(dxf);
  const auto model = simrob3d::extrude_map(map, 0.30);
  const fs::path out = dir.file("world" + ext);
  simrob3d::write_model(model, out);
  CHECK(dir.file_count() == 2);  // the blueprint and the model: no temporary left behind

  const auto sliced = slice_model(out, {.slice_height = 0.10});
  CHECK(all_counter_clockwise(sliced));
  require_same_footprint(sliced, footprint(map), 1e-5);
  // The walls stand 0.30 m high: a plane above them finds nothing.
  CHECK_THAT(slice_error(out, {.slice_height = 0.31}), Catch::Contains("no geometry crosses"));
}

TEST_CASE("models beyond 65535 vertices are split into meshes .3ds can hold",
          "[simulator][model]") {
  hycar::test::TempDir dir;
  // A round room of 30000 edges: 120000 wall vertices.
  constexpr int kEdges = 30000;
  mrpt::math::TPolygon2D outer;
  for (int i = 0; i < kEdges; ++i) {
    const double a = 2 * std::numbers::pi * i / kEdges;
    outer.emplace_back(5 + 4 * std::cos(a), 5 + 4 * std::sin(a));
  }
  const hycar::maps::PolygonMap map({hycar::maps::PolygonWithHoles{outer, {}}});
  const fs::path out = dir.file("round.3ds");
  simrob3d::write_model(simrob3d::extrude_map(map, 0.3), out);
  auto sliced = slice_model(out, {.slice_height = 0.1});
  REQUIRE(sliced.size() == 2);  // the building's outside and the round room
  std::sort(sliced.begin(), sliced.end(),
            [](const Ring& a, const Ring& b) { return a.size() < b.size(); });
  const Ring& room = sliced[1];
  CHECK(simrob3d::ring_area(room) == Approx(map.free_area()).epsilon(1e-6));
  // Points closer than a micrometre to the line through their neighbours may go, no more.
  CHECK(room.size() > kEdges / 10);
  double worst = 0;
  for (const auto& p : room)
    worst = std::max(worst, std::fabs(std::hypot(p.x - 5, p.y - 5) - 4));
  CHECK(worst < 1e-5);
}

TEST_CASE("models are written only in the formats named by their extension", "[simulator][model]") {
  hycar::test::TempDir dir;
  const auto model = simrob3d::extrude_map(blueprint(kTrinityDxf), 0.3);
  CHECK_THROWS_AS(simrob3d::check_model_extension(dir.file("world.fbx")), hycar::InputError);
  CHECK_NOTHROW(simrob3d::check_model_extension(dir.file("WORLD.3DS")));
  CHECK_THROWS_WITH(simrob3d::write_model(model, dir.file("world.txt")),
                    Catch::StartsWith(dir.file("world.txt").string()) &&
                        Catch::Contains("unsupported model format '.txt'"));
  CHECK_THROWS_AS(simrob3d::write_model(model, dir.file("no/such/dir/world.obj")),
                  hycar::InputError);
  CHECK(dir.file_count() == 0);
  CHECK_THROWS_AS(simrob3d::extrude_map(blueprint(kTrinityDxf), 0.0), hycar::InputError);
}

TEST_CASE("a large floor plan survives the round trip through .3ds", "[simulator][model]") {
  hycar::test::TempDir dir;
  const auto map = blueprint(fs::path(HYCAR_SOURCE_DIR) / "maps" / "office.dxf");
  const fs::path out = dir.file("office.3ds");
  simrob3d::write_model(simrob3d::extrude_map(map, 0.30), out);
  const auto sliced = slice_model(out, {.slice_height = 0.10});
  const auto expected = footprint(map);
  REQUIRE(sliced.size() == expected.size());
  const auto a = sorted_abs_areas(sliced), b = sorted_abs_areas(expected);
  for (std::size_t i = 0; i < a.size(); ++i)
    CHECK(a[i] == Approx(b[i]).margin(1e-4));
  CHECK(total_perimeter(sliced) == Approx(total_perimeter(expected)).margin(1e-3));
}

// assimp's own test models (Debian's assimp-testmodels, which tools/install-deps.sh installs).
namespace {

const fs::path kAssimpModels = "/usr/share/assimp/models";

// What slicing gives, rings or the error, so that two ways of slicing can be compared.
std::string outcome_of(const std::function<std::vector<Ring>()>& slice) {
  try {
    std::ostringstream s;
    s.precision(17);
    for (const auto& ring : slice()) {
      for (const auto& p : ring)
        s << p.x << ' ' << p.y << ' ';
      s << '\n';
    }
    return s.str();
  } catch (const hycar::InputError& e) {
    return std::string("error: ") + e.what();
  }
}

}  // namespace

TEST_CASE("a model whose import needs more than the memory cap is refused in one line",
          "[simulator][model][bounded]") {
  const fs::path oom = kAssimpModels / "invalid" / "OutOfMemory.off";
  INFO("needs " << oom << " from assimp-testmodels (tools/install-deps.sh)");
  REQUIRE(fs::exists(oom));
  // 309 bytes declaring 1.3e9 vertices: assimp asks for 16 GB at once.
  CHECK(slice_error(oom, {}) ==
        oom.string() +
            ": reading it needs more than the memory cap of 1024 MiB set by "
            "[world] model_max_memory_mib");
  // The cap is what refuses it, and it applies to any model: 20,000 boxes (240,000 triangles,
  // tens of MB once imported) fit under the default cap, not under 4 MiB.
  hycar::test::TempDir dir;
  std::vector<Tri> boxes;
  for (int i = 0; i < 20000; ++i) {
    const double x = 0.2 * (i % 200), y = 0.2 * (i / 200);
    const auto one = box({x, y, 0}, {x + 0.1, y + 0.1, 1});
    boxes.insert(boxes.end(), one.begin(), one.end());
  }
  const fs::path many = dir.file("boxes.obj");
  write_obj(many, boxes, 1, false);
  ModelImportOptions tight;
  tight.memory.mib = 4;
  CHECK(slice_error(many, tight) ==
        many.string() +
            ": reading it needs more than the memory cap of 4 MiB set by "
            "[world] model_max_memory_mib");
  CHECK(slice_model(many, {}).size() == 20000);
}

TEST_CASE("models sliced under the memory cap come out as without it, bit for bit",
          "[simulator][model][bounded]") {
  INFO("needs " << kAssimpModels << " from assimp-testmodels (tools/install-deps.sh)");
  REQUIRE(fs::is_directory(kAssimpModels));
  const ModelImportOptions options{.slice_height = 0.1};
  const auto cube = slice_model(kAssimpModels / "OFF" / "Cube.off", options);
  REQUIRE(cube.size() == 1);
  CHECK(std::fabs(simrob3d::ring_area(cube[0])) == Approx(1.0));
  int sliced = 0;
  for (const char* name :
       {"OFF/Cube.off", "OFF/Wuson.off", "OBJ/box.obj", "OBJ/spider.obj", "PLY/cube_binary.ply",
        "PLY/Wuson.ply", "STL/Spider_binary.stl", "STL/Wuson.stl", "invalid/empty.off",
        "invalid/empty.3ds", "invalid/empty.obj", "invalid/malformed.obj",
        "invalid/malformed2.obj"}) {
    INFO(name);
    const fs::path model = kAssimpModels / name;
    const std::string bounded = outcome_of([&] { return slice_model(model, options); });
    CHECK(bounded == outcome_of([&] { return slice_model_unbounded(model, options); }));
    sliced += bounded.rfind("error: ", 0) != 0;
  }
  CHECK(sliced >= 5);
}
