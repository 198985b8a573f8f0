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
#include "support/temp_dir.h"

using simrob3d::ModelImportOptions;
using simrob3d::Ring;
using simrob3d::slice_model;
using simrob3d::slice_model_unbounded;
using simrob3d::UpAxis;
using simrob3d::WorldOptions;

namespace {

namespace fs = std::filesystem;
using V3 = std::array<double, 3>;
using Tri = std::array<V3, 3>;

const fs::path kTrinityDxf = fs::path(HYCAR_SOURCE_DIR) / "maps" / "trinity.dxf";
const fs::path kTrinity3ds = fs::path(HYCAR_SOURCE_DIR) / "maps" / "trinity.3ds";

hycar::maps::PolygonMap blueprint(const fs::path& dxf) {
  const auto options = hycar::maps::MapsConfig::load(hycar::config::ConfigFile()).dxf;
  return hycar::maps::PolygonMap::from_drawing(hycar::maps::read_dxf(dxf, options), options);
}

// The walls' outlines in the blueprint: its outside extent and every outline of free space.
std::vector<Ring> footprint(const hycar::maps::PolygonMap& map) {
  const auto lo = map.min_corner(), hi = map.max_corner();
  std::vector<Ring> rings{{{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}}};
  for (const auto& poly : map.free_space()) {
    rings.emplace_back(poly.outer.begin(), poly.outer.end());
    for (const auto& h : poly.holes)
      rings.emplace_back(h.begin(), h.end());
  }
  return rings;
}

double point_segment_distance(const mrpt::math::TPoint2D& p, const mrpt::math::TPoint2D& a,
                              const mrpt::math::TPoint2D& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

struct Deviation {
  double max = 0, mean = 0;
};

// How far the outlines `from` stray from the outlines `to`: points every 5 mm along every edge
// of `from` (its vertices included), each measured to the nearest edge of `to`.
Deviation deviation(const std::vector<Ring>& from, const std::vector<Ring>& to) {
  Deviation d;
  std::size_t n = 0;
  for (const auto& ring : from) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const auto& a = ring[i];
      const auto& b = ring[(i + 1) % ring.size()];
      const int steps =
          std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.005)));
      for (int s = 0; s < steps; ++s) {
        const double t = static_cast<double>(s) / steps;
        const mrpt::math::TPoint2D p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        double best = std::numeric_limits<double>::infinity();
        for (const auto& other : to) {
          for (std::size_t j = 0; j < other.size(); ++j)
            best =
                std::min(best, point_segment_distance(p, other[j], other[(j + 1) % other.size()]));
        }
        d.max = std::max(d.max, best);
        d.mean += best;
        ++n;
      }
    }
  }
  d.mean = n ? d.mean / static_cast<double>(n) : 0.0;
  return d;
}

std::vector<double> sorted_abs_areas(const std::vector<Ring>& rings) {
  std::vector<double> a;
  for (const auto& r : rings)
    a.push_back(std::fabs(simrob3d::ring_area(r)));
  std::sort(a.begin(), a.end());
  return a;
}

double total_perimeter(const std::vector<Ring>& rings) {
  double p = 0;
  for (const auto& r : rings)
    p += simrob3d::ring_perimeter(r);
  return p;
}

// Both the blueprint's outlines and the model's, in both directions, within `tolerance`; the
// rings pair up one to one by area.
void require_same_footprint(const std::vector<Ring>& sliced, const std::vector<Ring>& expected,
                            double tolerance) {
  REQUIRE(sliced.size() == expected.size());
  const auto a = sorted_abs_areas(sliced), b = sorted_abs_areas(expected);
  for (std::size_t i = 0; i < a.size(); ++i)
    CHECK(a[i] == Approx(b[i]).margin(tolerance * total_perimeter(expected)));
  CHECK(total_perimeter(sliced) == Approx(total_perimeter(expected)).margin(8 * tolerance));
  const Deviation model_to_map = deviation(sliced, expected);
  const Deviation map_to_model = deviation(expected, sliced);
  CHECK(model_to_map.max <= tolerance);
  CHECK(map_to_model.max <= tolerance);
  CHECK(model_to_map.mean <= tolerance);
  CHECK(map_to_model.mean <= tolerance);
}

// A triangle soup written as Wavefront OBJ by hand, so the importer is checked against a file
// that none of our own code produced. World coordinates are in metres, Z up; the file gets them
// in `units_per_m` and, when asked, Y up.
void write_obj(const fs::path& path, const std::vector<Tri>& tris, double units_per_m, bool y_up) {
  std::ofstream out(path);
  out << "# test fixture\n";
  for (const auto& t : tris) {
    for (const auto& p : t) {
      const double x = p[0] * units_per_m, y = p[1] * units_per_m, z = p[2] * units_per_m;
      if (y_up)
        out << "v " << x << " " << z << " " << -y << "\n";
      else
        out << "v " << x << " " << y << " " << z << "\n";
    }
  }
  for (std::size_t i = 0; i < tris.size(); ++i)
    out << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
}

// An axis-aligned box as twelve triangles facing out.
std::vector<Tri> box(V3 lo, V3 hi) {
  auto corner = [&](int i) {
    return V3{i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]};
  };
  static constexpr int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Tri> tris;
  for (const auto& q : kQuads) {
    tris.push_back({corner(q[0]), corner(q[1]), corner(q[2])});
    tris.push_back({corner(q[0]), corner(q[2]), corner(q[3])});
  }
  return tris;
}

std::vector<Tri> operator+(std::vector<Tri> a, const std::vector<Tri>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<Tri> flipped(std::vector<Tri> tris) {
  for (auto& t : tris)
    std::swap(t[1], t[2]);
  return tris;
}

struct Bounds {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};

Bounds bounds(const std::vector<Ring>& rings) {
  Bounds b;
  for (const auto& r : rings) {
    for (const auto& p : r) {
      b.x0 = std::min(b.x0, p.x);
      b.y0 = std::min(b.y0, p.y);
      b.x1 = std::max(b.x1, p.x);
      b.y1 = std::max(b.y1, p.y);
    }
  }
  return b;
}

bool all_counter_clockwise(const std::vector<Ring>& rings) {
  return std::all_of(rings.begin(), rings.end(),
                     [](const Ring& r) { return simrob3d::ring_area(r) > 0; });
}

std::string slice_error(const fs::path& model, const ModelImportOptions& options) {
  try {
    slice_model(model, options);
  } catch (const hycar::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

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
