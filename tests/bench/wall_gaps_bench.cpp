// Speed of reading plans whose doorways are gaps between wall ends, at default settings (issue
// 13). Target: a 40-room plan, DXF -> grid -> topology at 5 cm, under 2 s on the 2-core
// reference machine. The plans are 8 x 5 rooms of 4 x 3.5 m, every room joined to its
// neighbours by 0.9 m gaps and the first one open to the outside, drawn once with one line per
// wall and once with double-line walls of closed outlines, 0.15 m thick.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <functional>

#include "hycar/maps/dxf_writer.h"
#include "hycar/maps/environment.h"
#include "scratch.h"

using namespace hycar::maps;

namespace {

constexpr int kCols = 8, kRows = 5;
constexpr double kRoomW = 4.0, kRoomH = 3.5, kGap = 0.9, kThick = 0.15;

// Calls wall(x0, y0, x1, y1) for every wall piece along the room grid's lines, leaving a gap in
// the middle of each interior wall and of the first room's south wall.
void for_each_wall_piece(const std::function<void(double, double, double, double)>& wall) {
  auto run = [&](double x0, double y0, double x1, double y1, bool gap) {
    if (!gap) {
      wall(x0, y0, x1, y1);
      return;
    }
    const double mx = (x0 + x1) / 2, my = (y0 + y1) / 2;
    const double hx = x0 == x1 ? 0 : kGap / 2, hy = y0 == y1 ? 0 : kGap / 2;
    wall(x0, y0, mx - hx, my - hy);
    wall(mx + hx, my + hy, x1, y1);
  };
  for (int j = 0; j <= kRows; ++j) {
    for (int i = 0; i < kCols; ++i) {
      const bool interior = j > 0 && j < kRows;
      run(i * kRoomW, j * kRoomH, (i + 1) * kRoomW, j * kRoomH, interior || (i == 0 && j == 0));
    }
  }
  for (int i = 0; i <= kCols; ++i) {
    for (int j = 0; j < kRows; ++j)
      run(i * kRoomW, j * kRoomH, i * kRoomW, (j + 1) * kRoomH, i > 0 && i < kCols);
  }
}

void write_single_line(const std::filesystem::path& path) {
  DxfWriter w(6);
  for_each_wall_piece(
      [&](double x0, double y0, double x1, double y1) { w.line("WALL", x0, y0, x1, y1); });
  w.save(path);
}

// Each piece an outline around its centre-line; pieces overlap where walls meet.
void write_double_line(const std::filesystem::path& path) {
  DxfWriter w(6);
  const double h = kThick / 2;
  for_each_wall_piece([&](double x0, double y0, double x1, double y1) {
    const double ax = std::min(x0, x1) - h, bx = std::max(x0, x1) + h;
    const double ay = std::min(y0, y1) - h, by = std::max(y0, y1) + h;
    w.polyline("WALL", {{ax, ay}, {bx, ay}, {bx, by}, {ax, by}}, true);
  });
  w.save(path);
}

void convert(const char* what, const std::filesystem::path& dxf) {
  MapsConfig config;
  config.grid.resolution = 0.05;
  const Environment env = Environment::build(dxf, config, true);
  const auto& t = env.timings;
  std::printf(
      "%s: read %.3f s, polygons %.3f s, grid %.3f s, topology %.3f s, total %.3f s\n  %s\n", what,
      t.read_s, t.polygons_s, t.grid_s, t.topology_s, t.total(), env.summary().c_str());
  BENCHMARK(what) {
    return Environment::build(dxf, config, true).topology->regions().size();
  };
}

}  // namespace

TEST_CASE("40 single-line rooms joined by wall gaps, at 5 cm", "[bench][maps][gaps]") {
  const auto dxf = hycar::test::scratch("single40.dxf");
  write_single_line(dxf);
  convert("40 rooms, single-line walls, 5 cm", dxf);
  std::filesystem::remove(dxf);
}

TEST_CASE("40 double-line rooms joined by wall gaps, at 5 cm", "[bench][maps][gaps]") {
  const auto dxf = hycar::test::scratch("double40.dxf");
  write_double_line(dxf);
  convert("40 rooms, double-line walls, 5 cm", dxf);
  std::filesystem::remove(dxf);
}
