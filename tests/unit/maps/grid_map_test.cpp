#include "hycar/maps/grid_map.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/grid_options.h"
#include "hycar/maps/polygon_map.h"

using hycar::InputError;
using hycar::maps::GridMap;
using hycar::maps::GridOptions;
using hycar::maps::PolygonMap;
using hycar::maps::PolygonWithHoles;
using mrpt::math::TPoint2D;
using mrpt::math::TPolygon2D;

namespace {

TPolygon2D ccw_rect(double x0, double y0, double x1, double y1) {
  return TPolygon2D(std::vector<TPoint2D>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

TPolygon2D cw_rect(double x0, double y0, double x1, double y1) {
  return TPolygon2D(std::vector<TPoint2D>{{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}});
}

// A square of half-size h centred at c, turned by `angle`; clockwise, to serve as a hole.
TPolygon2D cw_turned_square(TPoint2D c, double h, double angle) {
  std::vector<TPoint2D> v;
  for (int k = 3; k >= 0; --k) {
    const double a = angle + std::numbers::pi / 4 + k * std::numbers::pi / 2;
    v.push_back({c.x + h * std::sqrt(2.0) * std::cos(a), c.y + h * std::sqrt(2.0) * std::sin(a)});
  }
  return TPolygon2D(v);
}

GridOptions grid_options(double resolution, double robot_radius = 0.0) {
  GridOptions o;
  o.resolution = resolution;
  o.robot_radius = robot_radius;
  return o;
}

double grid_free_area(const GridMap& g) {
  return static_cast<double>(g.free_cell_count()) * g.resolution() * g.resolution();
}

double relative_area_error(const PolygonMap& map, double resolution) {
  const GridMap g = GridMap::rasterize(map, grid_options(resolution));
  return std::abs(grid_free_area(g) - map.free_area()) / map.free_area();
}

// Offsets keep edges off cell boundaries and cell centres, as real blueprints are.
PolygonMap square_room() {
  return PolygonMap({{ccw_rect(0.0037, 0.0061, 1.0037, 1.0061), {}}});
}

PolygonMap room_with_hole() {
  return PolygonMap(
      {{ccw_rect(0.0037, 0.0061, 2.0037, 1.5061), {cw_rect(0.71, 0.52, 1.23, 1.04)}}});
}

PolygonMap l_shape() {
  return PolygonMap({{TPolygon2D(std::vector<TPoint2D>{{0.013, 0.007},
                                                       {1.813, 0.007},
                                                       {1.813, 0.617},
                                                       {0.623, 0.617},
                                                       {0.623, 1.417},
                                                       {0.013, 1.417}}),
                      {}}});
}

// The size of the paper's arena: a 2.48 m square cut into rooms by thin walls (holes), with a
// chamfered corner, a turned pillar and a second, separate closet, so that edges of every
// direction and several pieces are rasterised together.
PolygonMap arena_with_rooms() {
  const double o = 0.0043;  // keeps edges off the cell lattice
  const TPolygon2D outer(std::vector<TPoint2D>{
      {o, o}, {2.48 + o, o}, {2.48 + o, 2.18 + o}, {2.18 + o, 2.48 + o}, {o, 2.48 + o}});
  std::vector<TPolygon2D> walls = {
      cw_rect(1.2 + o, 0.15 + o, 1.23 + o, 1.1 + o),    // between the two lower rooms
      cw_rect(1.2 + o, 1.45 + o, 1.23 + o, 2.3 + o),    // between the two upper rooms
      cw_rect(0.15 + o, 1.2 + o, 1.0 + o, 1.23 + o),    // left rooms, door at the middle
      cw_rect(1.45 + o, 1.2 + o, 2.3 + o, 1.23 + o),    // right rooms
      cw_turned_square({1.8 + o, 0.6 + o}, 0.12, 0.5),  // pillar
  };
  const PolygonWithHoles main{outer, walls};
  const PolygonWithHoles closet{ccw_rect(2.6 + o, 0.2 + o, 3.1 + o, 0.9 + o), {}};
  return PolygonMap({main, closet});
}

}  // namespace

TEST_CASE("GridMap: free area matches the polygons' exact area at 1 cm", "[maps][grid]") {
  SECTION("square room") {
    CHECK(relative_area_error(square_room(), 0.01) < 0.01);
  }
  SECTION("room with a square hole") {
    CHECK(relative_area_error(room_with_hole(), 0.01) < 0.01);
  }
  SECTION("L-shape") {
    CHECK(relative_area_error(l_shape(), 0.01) < 0.01);
  }
  SECTION("arena-size map with rooms") {
    CHECK(relative_area_error(arena_with_rooms(), 0.01) < 0.01);
  }
}

TEST_CASE("GridMap: cell is free exactly when its centre is in free space", "[maps][grid]") {
  const auto res = GENERATE(0.01, 0.02, 0.037);
  const PolygonMap map = arena_with_rooms();
  const GridMap g = GridMap::rasterize(map, grid_options(res));
  int wrong = 0;
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      if (g.is_free(cx, cy) != map.is_free(g.cell_center(cx, cy)))
        ++wrong;
    }
  }
  CAPTURE(res, g.width(), g.height());
  CHECK(wrong == 0);
}

TEST_CASE("GridMap: holes stay occupied", "[maps][grid]") {
  const GridMap g = GridMap::rasterize(room_with_hole(), grid_options(0.01));
  CHECK_FALSE(g.is_free(g.cell_x(0.97), g.cell_y(0.78)));
  CHECK(g.is_free(g.cell_x(0.3), g.cell_y(0.78)));
}

TEST_CASE("GridMap: cell geometry", "[maps][grid]") {
  const PolygonMap map = square_room();
  GridOptions o = grid_options(0.01);
  o.margin = 0.05;
  const GridMap g = GridMap::rasterize(map, o);

  SECTION("extent covers the map plus the margin, on whole cells") {
    CHECK(g.x_min() <= map.min_corner().x - o.margin + 1e-12);
    CHECK(g.y_min() <= map.min_corner().y - o.margin + 1e-12);
    CHECK(g.x_min() > map.min_corner().x - o.margin - g.resolution());
    CHECK(g.x_min() + g.width() * g.resolution() >= map.max_corner().x + o.margin - 1e-12);
    CHECK(g.y_min() + g.height() * g.resolution() >= map.max_corner().y + o.margin - 1e-12);
    CHECK(g.width() == 111);  // 1 m + 2 x 5 cm, plus one cell for the off-lattice corners
    CHECK(g.height() == 111);
    CHECK(g.cell_count() == 111u * 111u);
  }
  SECTION("cell_center and cell_x/cell_y round-trip") {
    for (int cx : {0, 1, 17, g.width() - 1}) {
      for (int cy : {0, 5, 64, g.height() - 1}) {
        const TPoint2D c = g.cell_center(cx, cy);
        CHECK(g.cell_x(c.x) == cx);
        CHECK(g.cell_y(c.y) == cy);
        CHECK(g.inside(cx, cy));
      }
    }
    CHECK(g.cell_x(g.x_min() + 1e-9) == 0);
    CHECK(g.cell_x(g.x_min() - 1e-9) == -1);
    CHECK_FALSE(g.inside(-1, 0));
    CHECK_FALSE(g.inside(0, g.height()));
    CHECK_FALSE(g.inside(g.cell_x(1e300), 0));
    CHECK_FALSE(g.inside(g.cell_x(std::nan("")), 0));
  }
  SECTION("margin cells are occupied") {
    int free_in_margin = 0;
    for (int cy = 0; cy < g.height(); ++cy) {
      for (int cx = 0; cx < g.width(); ++cx) {
        const TPoint2D c = g.cell_center(cx, cy);
        const bool in_margin = c.x < map.min_corner().x || c.x > map.max_corner().x ||
                               c.y < map.min_corner().y || c.y > map.max_corner().y;
        if (in_margin && g.is_free(cx, cy))
          ++free_in_margin;
      }
    }
    CHECK(free_in_margin == 0);
    for (int i = 0; i < g.width(); ++i) {
      CHECK_FALSE(g.is_free(i, 0));
      CHECK_FALSE(g.is_free(i, 4));
      CHECK_FALSE(g.is_free(0, i));
      CHECK_FALSE(g.is_free(g.width() - 1, i));
    }
  }
  SECTION("the MRPT copy has the same geometry and cells") {
    const auto m = g.to_mrpt();
    CHECK(m.getSizeX() == static_cast<unsigned>(g.width()));
    CHECK(m.getSizeY() == static_cast<unsigned>(g.height()));
    CHECK(m.getXMin() == Approx(g.x_min()).margin(1e-6));
    CHECK(m.getYMin() == Approx(g.y_min()).margin(1e-6));
    CHECK(m.getResolution() == Approx(g.resolution()).epsilon(1e-6));
    int wrong = 0;
    for (int cy = 0; cy < g.height(); ++cy) {
      for (int cx = 0; cx < g.width(); ++cx) {
        if ((m.getCell(cx, cy) > 0.5f) != g.is_free(cx, cy))
          ++wrong;
      }
    }
    CHECK(wrong == 0);
    CHECK(m.getCell(g.cell_x(0.5), g.cell_y(0.5)) > 0.99f);
    CHECK(m.getCell(0, 0) < 0.01f);
    // As MRPT's own algorithms read it.
    CHECK(m.isStaticCell(0, 0));
    CHECK_FALSE(m.isStaticCell(g.cell_x(0.5), g.cell_y(0.5)));
  }
}

TEST_CASE("GridMap: configuration space keeps the robot radius from obstacles", "[maps][grid]") {
  const PolygonMap room({{ccw_rect(0.0037, 0.0061, 1.0037, 1.0061), {}}});

  SECTION("radius 0 gives the free layer") {
    const GridMap g = GridMap::rasterize(room, grid_options(0.01, 0.0));
    CHECK(g.cspace_free_cells() == g.free_cells());
  }
  SECTION("radius 0.1 m leaves about 0.8 m x 0.8 m") {
    const double res = 0.01;
    const double r = 0.1;
    const GridMap g = GridMap::rasterize(room, grid_options(res, r));
    const int mid_x = g.cell_x(0.5037);
    const int mid_y = g.cell_y(0.5061);
    int row = 0;
    int column = 0;
    for (int cx = 0; cx < g.width(); ++cx)
      row += g.is_cspace_free(cx, mid_y);
    for (int cy = 0; cy < g.height(); ++cy)
      column += g.is_cspace_free(mid_x, cy);
    CHECK(std::abs(row - 80) <= 2);
    CHECK(std::abs(column - 80) <= 2);

    std::size_t cspace = 0;
    int unsafe = 0;
    int not_free = 0;
    for (int cy = 0; cy < g.height(); ++cy) {
      for (int cx = 0; cx < g.width(); ++cx) {
        if (!g.is_cspace_free(cx, cy))
          continue;
        ++cspace;
        if (!g.is_free(cx, cy))
          ++not_free;
        const TPoint2D c = g.cell_center(cx, cy);
        const double clearance = std::min({c.x - 0.0037, 1.0037 - c.x, c.y - 0.0061, 1.0061 - c.y});
        if (clearance < r - res)
          ++unsafe;
      }
    }
    CHECK(not_free == 0);
    CHECK(unsafe == 0);
    CHECK(cspace * res * res == Approx(0.64).margin(2 * 0.02 * 0.8));
  }
  SECTION("the grid edge bounds free space even without a margin") {
    GridOptions o = grid_options(0.01, 0.1);
    o.margin = 0;
    const GridMap g = GridMap::rasterize(room, o);
    CHECK_FALSE(g.is_cspace_free(g.cell_x(0.05), g.cell_y(0.5)));
    CHECK(g.is_cspace_free(g.cell_x(0.5), g.cell_y(0.5)));
  }
}

TEST_CASE("GridMap: refuses to exceed max_memory_mib before allocating", "[maps][grid]") {
  const PolygonMap huge({{ccw_rect(0, 0, 1000, 1000), {}}});
  GridOptions o = grid_options(0.001);
  o.max_memory_mib = 64;
  try {
    (void)GridMap::rasterize(huge, o);
    FAIL("no InputError");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(e.where().section == "grid");
    CHECK(e.where().key == "max_memory_mib");
    CHECK_THAT(what, Catch::Contains("max_memory_mib"));
    CHECK_THAT(what, Catch::Contains("1000100x1000100 cells"));
    CHECK_THAT(what, Catch::Contains("64 MiB cap"));
    const double mib = std::ceil(1000100.0 * 1000100.0 * GridMap::bytes_per_cell() / (1 << 20));
    CHECK_THAT(
        what, Catch::Contains("at 0.001 m and need " + std::to_string(std::llround(mib)) + " MiB"));
    CHECK_THAT(what, Catch::Contains("coarser resolution"));
  }

  SECTION("a side too long for int is refused too") {
    const PolygonMap endless({{ccw_rect(0, 0, 1e7, 1), {}}});
    o.max_memory_mib = 1 << 30;
    CHECK_THROWS_AS(GridMap::rasterize(endless, o), InputError);
  }
  SECTION("a grid within the cap is built") {
    o.resolution = 1.0;
    CHECK(GridMap::rasterize(huge, o).width() == 1002);  // -1 m .. 1001 m on whole cells
  }
}

TEST_CASE("GridMap: options schema validates the grid section", "[maps][grid]") {
  using hycar::config::ConfigFile;
  const auto& schema = GridOptions::schema();
  CHECK(schema.section() == "grid");

  SECTION("values load") {
    const GridOptions o = schema.load(ConfigFile::from_text(
        "[grid]\nresolution = 0.02\nrobot_radius = 0.15\nmargin = 0\nmax_memory_mib = 100\n"));
    CHECK(o.resolution == 0.02);
    CHECK(o.robot_radius == 0.15);
    CHECK(o.margin == 0);
    CHECK(o.max_memory_mib == 100);
  }
  SECTION("resolution 0 is out of range") {
    try {
      (void)schema.load(ConfigFile::from_text("[grid]\nresolution = 0\n"));
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(e.where().key == "resolution");
      CHECK_THAT(std::string(e.what()), Catch::Contains("resolution"));
    }
  }
  SECTION("a misspelt key names the right one") {
    try {
      (void)schema.load(ConfigFile::from_text("[grid]\nresolutoin = 0.02\n"));
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains("did you mean 'resolution'"));
    }
  }
  SECTION("max_memory_mib must be a positive integer") {
    CHECK_THROWS_AS(schema.load(ConfigFile::from_text("[grid]\nmax_memory_mib = 0\n")), InputError);
    CHECK_THROWS_AS(schema.load(ConfigFile::from_text("[grid]\nmax_memory_mib = 1.5\n")),
                    InputError);
  }
}
