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

TEST_CASE("the committed trinity.3ds sliced at sensor height is the blueprint's footprint",
          "[simulator][model]") {
  REQUIRE(fs::exists(kTrinity3ds));
  const auto sliced = slice_model(kTrinity3ds, {.slice_height = 0.10});
  CHECK(all_counter_clockwise(sliced));
  require_same_footprint(sliced, footprint(blueprint(kTrinityDxf)), 0.01);
}

TEST_CASE("a model in centimetres with Y up slices to its size in metres", "[simulator][model]") {
  hycar::test::TempDir dir;
  // A 4 x 3 m room inside 10 cm walls 2.5 m high, on a 1 cm floor slab: four wall rings.
  const auto room = box({0, 0, 0}, {4, 3, 0.01}) + box({0, 0, 0}, {4, 0.1, 2.5}) +
                    box({0, 2.9, 0}, {4, 3, 2.5}) + box({0, 0.1, 0}, {0.1, 2.9, 2.5}) +
                    box({3.9, 0.1, 0}, {4, 2.9, 2.5});
  const fs::path obj = dir.file("room.obj");
  write_obj(obj, room, 100.0, true);

  const auto rings =
      slice_model(obj, {.metres_per_unit = 0.01, .up_axis = UpAxis::Y, .slice_height = 0.10});
  REQUIRE(rings.size() == 4);
  CHECK(all_counter_clockwise(rings));
  const auto areas = sorted_abs_areas(rings);
  CHECK(areas[0] == Approx(0.28).margin(1e-6));
  CHECK(areas[1] == Approx(0.28).margin(1e-6));
  CHECK(areas[2] == Approx(0.40).margin(1e-6));
  CHECK(areas[3] == Approx(0.40).margin(1e-6));
  const Bounds b = bounds(rings);
  CHECK(b.x0 == Approx(0).margin(1e-6));
  CHECK(b.y0 == Approx(0).margin(1e-6));
  CHECK(b.x1 == Approx(4).margin(1e-6));
  CHECK(b.y1 == Approx(3).margin(1e-6));
  // Straight walls come out as four corners, whatever the triangles were.
  for (const auto& r : rings)
    CHECK(r.size() == 4);

  SECTION("read as Z up instead, the same file is a different world") {
    const auto wrong =
        slice_model(obj, {.metres_per_unit = 0.01, .up_axis = UpAxis::Z, .slice_height = 0.10});
    CHECK(wrong.size() != 4);
  }
}

TEST_CASE("geometry that does not reach the plane is ignored", "[simulator][model]") {
  hycar::test::TempDir dir;
  const fs::path obj = dir.file("boxes.obj");
  write_obj(obj, box({0, 0, 0}, {0.5, 0.5, 0.05}) + box({1, 0, 0}, {1.3, 0.2, 1.0}), 1.0, false);
  const auto rings = slice_model(obj, {.slice_height = 0.10});
  REQUIRE(rings.size() == 1);
  CHECK(simrob3d::ring_area(rings[0]) == Approx(0.06).margin(1e-9));
  const Bounds b = bounds(rings);
  CHECK(b.x0 == Approx(1.0));
  CHECK(b.x1 == Approx(1.3));
}

TEST_CASE("slicing is exact when vertices lie on the plane", "[simulator][model]") {
  hycar::test::TempDir dir;
  const fs::path obj = dir.file("model.obj");
  ModelImportOptions at_half{.slice_height = 0.5};

  SECTION("two boxes stacked, their shared face on the plane") {
    write_obj(obj, box({0, 0, 0}, {1, 2, 0.5}) + box({0, 0, 0.5}, {1, 2, 1}), 1.0, false);
    const auto rings = slice_model(obj, at_half);
    REQUIRE(rings.size() == 1);
    CHECK(simrob3d::ring_area(rings[0]) == Approx(2.0).margin(1e-12));
    CHECK(rings[0].size() == 4);
  }
  SECTION("an octahedron whose equator is the plane") {
    const V3 bottom{0, 0, 0}, top{0, 0, 1};
    const V3 eq[4] = {{0.5, 0, 0.5}, {0, 0.5, 0.5}, {-0.5, 0, 0.5}, {0, -0.5, 0.5}};
    std::vector<Tri> tris;
    for (int i = 0; i < 4; ++i) {
      tris.push_back({bottom, eq[(i + 1) % 4], eq[i]});
      tris.push_back({top, eq[i], eq[(i + 1) % 4]});
    }
    write_obj(obj, tris, 1.0, false);
    const auto rings = slice_model(obj, at_half);
    REQUIRE(rings.size() == 1);
    CHECK(simrob3d::ring_area(rings[0]) == Approx(0.5).margin(1e-12));
  }
  SECTION("a box whose top is the plane") {
    write_obj(obj, box({0, 0, 0}, {1, 1, 0.5}), 1.0, false);
    const auto rings = slice_model(obj, at_half);
    REQUIRE(rings.size() == 1);
    CHECK(simrob3d::ring_area(rings[0]) == Approx(1.0).margin(1e-12));
  }
  SECTION("a pyramid that only touches the plane with its apex") {
    const V3 apex{0.5, 0.5, 0.5};
    const V3 base[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<Tri> tris{{base[0], base[2], base[1]}, {base[0], base[3], base[2]}};
    for (int i = 0; i < 4; ++i)
      tris.push_back({base[i], base[(i + 1) % 4], apex});
    write_obj(obj, tris, 1.0, false);
    CHECK_THAT(slice_error(obj, at_half), Catch::Contains("no geometry crosses the plane"));
  }
}

TEST_CASE("degenerate and duplicated outlines are dropped, touching ones kept apart",
          "[simulator][model]") {
  hycar::test::TempDir dir;
  const fs::path obj = dir.file("model.obj");
  const ModelImportOptions options{.slice_height = 0.10};

  SECTION("a box modelled double-sided is one ring") {
    const auto b = box({0, 0, 0}, {1, 1, 1});
    write_obj(obj, b + flipped(b), 1.0, false);
    const auto rings = slice_model(obj, options);
    REQUIRE(rings.size() == 1);
    CHECK(simrob3d::ring_area(rings[0]) == Approx(1.0));
  }
  SECTION("the same box twice is one ring") {
    const auto b = box({0, 0, 0}, {1, 1, 1});
    write_obj(obj, b + b, 1.0, false);
    CHECK(slice_model(obj, options).size() == 1);
  }
  SECTION("faces wound inconsistently still close") {
    auto b = box({0, 0, 0}, {1, 2, 1});
    for (std::size_t i = 0; i < b.size(); i += 3)
      std::swap(b[i][1], b[i][2]);
    write_obj(obj, b, 1.0, false);
    const auto rings = slice_model(obj, options);
    REQUIRE(rings.size() == 1);
    CHECK(simrob3d::ring_area(rings[0]) == Approx(2.0));
  }
  SECTION("boxes touching at a corner are two rings") {
    write_obj(obj, box({0, 0, 0}, {1, 1, 1}) + box({1, 1, 0}, {2, 2, 1}), 1.0, false);
    const auto rings = slice_model(obj, options);
    REQUIRE(rings.size() == 2);
    CHECK(simrob3d::ring_area(rings[0]) == Approx(1.0));
    CHECK(simrob3d::ring_area(rings[1]) == Approx(1.0));
  }
  SECTION("an open sheet next to a closed box is dropped") {
    const std::vector<Tri> sheet{{V3{3, 0, 0}, V3{4, 0, 0}, V3{4, 0, 1}},
                                 {V3{3, 0, 0}, V3{4, 0, 1}, V3{3, 0, 1}}};
    write_obj(obj, box({0, 0, 0}, {1, 1, 1}) + sheet, 1.0, false);
    const auto rings = slice_model(obj, options);
    REQUIRE(rings.size() == 1);
    CHECK(simrob3d::ring_area(rings[0]) == Approx(1.0));

    SECTION("and alone it is an error") {
      write_obj(obj, sheet, 1.0, false);
      const std::string e = slice_error(obj, options);
      CHECK_THAT(e, Catch::Contains(obj.string()));
      CHECK_THAT(e, Catch::Contains("no outline closes at 0.10 m above the floor (1 open chain)"));
    }
  }
}

TEST_CASE("bad models and options are input errors naming the file", "[simulator][model]") {
  hycar::test::TempDir dir;
  const ModelImportOptions options;

  SECTION("missing file") {
    const fs::path missing = dir.file("nowhere.3ds");
    const std::string e = slice_error(missing, options);
    CHECK_THAT(e, Catch::StartsWith(missing.string() + ": "));
    CHECK_THAT(e, Catch::Contains("no such model file"));
  }
  SECTION("random bytes named .3ds") {
    const fs::path corrupt = dir.file("corrupt.3ds");
    {
      std::mt19937 rng(3);
      std::ofstream out(corrupt, std::ios::binary);
      for (int i = 0; i < 4096; ++i)
        out.put(static_cast<char>(rng() & 0xff));
    }
    const std::string e = slice_error(corrupt, options);
    CHECK_THAT(e, Catch::StartsWith(corrupt.string() + ": cannot read model: "));
    CHECK(e.find('\n') == std::string::npos);
  }
  SECTION("a plane above everything") {
    const fs::path low = dir.file("low.obj");
    write_obj(low, box({0, 0, 0}, {1, 1, 0.05}), 1.0, false);
    CHECK(slice_error(low, {.slice_height = 0.10}) ==
          low.string() + ": no geometry crosses the plane at 0.10 m above the floor");
  }
  SECTION("options out of range") {
    const fs::path ok = dir.file("ok.obj");
    write_obj(ok, box({0, 0, 0}, {1, 1, 1}), 1.0, false);
    try {
      (void)WorldOptions::schema().load(
          hycar::config::ConfigFile::from_text("[world]\nmodel_up_axis = x\n"));
      FAIL("no error");
    } catch (const hycar::InputError& e) {
      CHECK(e.where().key == "model_up_axis");
      CHECK_THAT(e.what(), Catch::Contains("'x' is not one of: y, z"));
    }
    CHECK_THAT(slice_error(ok, {.slice_height = 0}), Catch::Contains("slice height must be > 0 m"));
    CHECK_THAT(slice_error(ok, {.slice_height = -0.1}),
               Catch::Contains("slice height must be > 0 m"));
    CHECK_THAT(slice_error(ok, {.metres_per_unit = 0}), Catch::Contains("metres per unit"));
    CHECK_THAT(slice_error(ok, {.slice_height = 0}), Catch::StartsWith(ok.string()));
  }
}
