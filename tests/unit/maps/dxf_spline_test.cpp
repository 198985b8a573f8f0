#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <vector>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/polygon_map.h"
#include "support/temp_dir.h"
#include "support/write_file.h"

using namespace hycar;
using namespace hycar::maps;
using Catch::Matchers::Contains;

// SPLINE entities written as CAD programs write them (group codes 70-74, knots as 40, control
// points as 10/20/30 with a weight 41 each, fit points as 11/21/31), not through our own writer,
// which has no SPLINE: what is checked is dxflib's reading and the curve's evaluation.
namespace {

struct Weighted {
  double x, y, w = 1.0;
};

struct SplineText {
  int degree = 2;
  int flags = 8;  // planar
  std::vector<double> knots{};
  std::vector<Weighted> control{};
  std::vector<Weighted> fit{};
};

std::string spline_entity(const std::string& layer, const SplineText& s) {
  std::ostringstream o;
  o.precision(17);
  o << "0\nSPLINE\n8\n"
    << layer << "\n70\n"
    << s.flags << "\n71\n"
    << s.degree << "\n72\n"
    << s.knots.size() << "\n73\n"
    << s.control.size() << "\n74\n"
    << s.fit.size() << "\n";
  for (const double k : s.knots)
    o << "40\n" << k << "\n";
  for (const auto& p : s.control)
    o << "10\n" << p.x << "\n20\n" << p.y << "\n30\n0.0\n41\n" << p.w << "\n";
  for (const auto& p : s.fit)
    o << "11\n" << p.x << "\n21\n" << p.y << "\n31\n0.0\n";
  return o.str();
}

// A circle of radius r about (cx, cy) as the exact rational quadratic NURBS of nine control
// points, closed.
SplineText circle(double cx, double cy, double r) {
  const double h = std::sqrt(0.5);
  SplineText s{.degree = 2, .flags = 1 + 4 + 8, .knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}};
  const double corners[9][2] = {{1, 0},   {1, 1},  {0, 1},  {-1, 1}, {-1, 0},
                                {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  for (int i = 0; i < 9; ++i)
    s.control.push_back({cx + r * corners[i][0], cy + r * corners[i][1], i % 2 ? h : 1.0});
  return s;
}

std::string dxf_text(const std::string& blocks, const std::string& entities) {
  return "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n6\n0\nENDSEC\n"
         "0\nSECTION\n2\nBLOCKS\n" +
         blocks + "0\nENDSEC\n0\nSECTION\n2\nENTITIES\n" + entities + "0\nENDSEC\n0\nEOF\n";
}

double ring_area(double inner) {
  return 3.14159265358979323846 * inner * inner;
}

}  // namespace

TEST_CASE("a wall drawn as a SPLINE is read as the curve its knots and weights describe",
          "[maps][dxf][spline]") {
  test::TempDir dir;
  DxfOptions o;
  o.arc_tolerance = 0.0005;

  SECTION("a round room: two rational splines, each an exact circle") {
    const auto path = dir.file("round.dxf");
    test::write_file(path, dxf_text("", spline_entity("WALLS", circle(2, 3, 1.0)) +
                                            spline_entity("WALLS", circle(2, 3, 1.1))));
    const DxfDrawing d = read_dxf(path, o);
    REQUIRE(d.walls.size() == 2);
    for (const auto& wall : d.walls) {
      CHECK(wall.closed);
      double r_min = 1e9, r_max = 0;
      for (const auto& p : wall.points) {
        const double r = std::hypot(p.x - 2, p.y - 3);
        r_min = std::min(r_min, r);
        r_max = std::max(r_max, r);
      }
      // Every chord point lies on the circle: the weights were read and used.
      CHECK(r_max - r_min < 1e-9);
    }
    const PolygonMap map = PolygonMap::from_drawing(d, o);
    CHECK(map.free_area() == Approx(ring_area(1.0)).epsilon(0.002));
    CHECK(map.is_free({2.0, 3.0}));
    CHECK_FALSE(map.is_free({2.0, 4.05}));
  }

  SECTION("the same splines in a block inserted at twice the size") {
    const auto path = dir.file("block.dxf");
    const std::string block = "0\nBLOCK\n8\n0\n2\nRING\n70\n0\n10\n0.0\n20\n0.0\n30\n0.0\n" +
                              spline_entity("0", circle(0, 0, 1.0)) +
                              spline_entity("0", circle(0, 0, 1.1)) + "0\nENDBLK\n8\n0\n";
    const std::string insert =
        "0\nINSERT\n8\nWALLS\n2\nRING\n10\n5.0\n20\n5.0\n30\n0.0\n41\n2.0\n"
        "42\n2.0\n43\n1.0\n";
    test::write_file(path, dxf_text(block, insert));
    const PolygonMap map = PolygonMap::from_drawing(read_dxf(path, o), o);
    CHECK(map.free_area() == Approx(ring_area(2.0)).epsilon(0.002));
    CHECK(map.is_free({5.0, 6.9}));
    CHECK_FALSE(map.is_free({5.0, 7.1}));
  }

  SECTION("an S-shaped cubic is followed within the chord tolerance") {
    // A 4 x 2 m room whose north side is a clamped cubic rising and falling 0.3 m: control
    // points (0,2) (1.33,2.6) (2.67,1.4) (4,2), whose curve crosses y = 2 at x = 2.
    const auto path = dir.file("wave.dxf");
    const SplineText wave{.degree = 3,
                          .knots = {0, 0, 0, 0, 1, 1, 1, 1},
                          .control = {{0, 2}, {4.0 / 3, 2.6}, {8.0 / 3, 1.4}, {4, 2}}};
    const std::string walls =
        "0\nLWPOLYLINE\n8\nWALLS\n90\n4\n70\n0\n10\n4.0\n20\n2.0\n10\n4.0\n20\n0.0\n10\n0.0\n20\n"
        "0.0\n10\n0.0\n20\n2.0\n";
    test::write_file(path, dxf_text("", walls + spline_entity("WALLS", wave)));
    const DxfDrawing d = read_dxf(path, o);
    REQUIRE(d.walls.size() == 2);
    const auto& curve = d.walls[1].points;
    CHECK(curve.front().x == Approx(0.0));
    CHECK(curve.back().x == Approx(4.0));
    // In Bernstein form, with the control points evenly spaced in x: x = 4t and
    // y = 2 + 1.8 t (1 - t) (1 - 2t).
    for (const double t : {0.1, 0.25, 0.5, 0.75, 0.9}) {
      const double x = 4 * t, y = 2 + 1.8 * t * (1 - t) * (1 - 2 * t);
      double nearest = 1e9;
      for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
        const auto& a = curve[i];
        const auto& b = curve[i + 1];
        const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
        const double u = std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0);
        nearest = std::min(nearest, std::hypot(a.x + u * dx - x, a.y + u * dy - y));
      }
      CHECK(nearest <= o.arc_tolerance * 1.0001);
    }
  }

  SECTION("a spline given by fit points only runs through them") {
    const auto path = dir.file("fit.dxf");
    const SplineText fit{.degree = 3, .fit = {{0, 0}, {1, 0.5}, {2, 0}}};
    test::write_file(path, dxf_text("", spline_entity("WALLS", fit)));
    const DxfDrawing d = read_dxf(path, o);
    REQUIRE(d.walls.size() == 1);
    REQUIRE(d.walls[0].points.size() == 3);
    CHECK(d.walls[0].points[1].y == Approx(0.5));
  }

  SECTION("a spline whose knots do not fit its control points is skipped, and said so") {
    const auto path = dir.file("broken.dxf");
    const SplineText broken{.degree = 2, .knots = {0, 1}, .control = {{0, 0}, {1, 1}, {2, 0}}};
    test::write_file(path, dxf_text("", spline_entity("WALLS", circle(0, 0, 1.0)) +
                                            spline_entity("WALLS", broken)));
    const DxfDrawing d = read_dxf(path, o);
    CHECK(d.walls.size() == 1);
    bool said = false;
    for (const auto& w : d.warnings)
      said = said || w.find("1 SPLINEs") != std::string::npos;
    CHECK(said);
  }
}
