// hycar-make-maps OUTDIR: generates the blueprints shipped in maps/ (see maps/README.md).
//
//   trinity.dxf  the Trinity College fire-fighting contest arena the paper runs on, drawn clean:
//                every wall a closed outline, so polygon maps can be read straight off it.
//   trinity-modified.dxf  the arena with a wall taken out and boxes put in: the world of the
//                localization runs whose map is out of date.
//   arena3d.obj, arena3d.dxf  the 3-D test arena (table, shelf, step, doorway) and the robot's
//                map of it (tools/arena3d.cpp).
//   office.dxf   a large office floor drawn the way CAD plans really arrive (double-line walls,
//                door swings on the wall layer, blocks, hatches, joints that do not quite meet),
//                to exercise the importer on more than the easy case.
//
// The output is deterministic: the same binary always writes the same bytes.

#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "arena3d.h"
#include "generator_main.h"
#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_writer.h"
#include "map_drawing.h"
#include "office_map.h"

namespace {

using hycar::maps::DxfWriter;
using map_drawing::add_rectangle;
using map_drawing::Rect;

// ---------------------------------------------------------------------------------------------
// Trinity arena. Centimetres, origin at the outer bottom-left corner; see maps/README.md for the
// sources of each dimension. Rooms are numbered after the candle positions F1..F4 of the
// Trinity-issued RP1 floor plan (room n holds candle Fn).
namespace trinity {

constexpr double kSize = 248;  // outside, both ways
constexpr double kWall = 2;    // every wall, outer and inner

// Wall bodies. Pieces meet face to face, never overlap, so each is one closed outline.
const Rect kWalls[] = {
    // Outer wall.
    {0, 0, kSize, kWall},
    {0, kSize - kWall, kSize, kSize},
    {0, kWall, kWall, kSize - kWall},
    {kSize - kWall, kWall, kSize, kSize - kWall},
    // Room 1, bottom left: top wall, and right wall above its doorway.
    {2, 126, 77, 128},
    {75, 48, 77, 126},
    // Room 2, the island: bottom, left, right, and the top stub beside its doorway.
    {123, 138, 200, 140},
    {123, 140, 125, 200},
    {198, 140, 200, 200},
    {171, 198, 198, 200},
    // Room 3, bottom right: left wall below its doorway, and top wall.
    {123, 2, 125, 40},
    {123, 86, 246, 88},
    // Room 4, top left: right wall, and bottom wall right of its doorway.
    {75, 182, 77, 246},
    {48, 180, 77, 182},
};

// One portal line per doorway, along the middle of the wall band, jamb to jamb.
struct Portal {
  double x0, y0, x1, y1;
};
const Portal kDoors[] = {
    {76, 2, 76, 48},       // Room 1
    {125, 199, 171, 199},  // Room 2
    {124, 40, 124, 86},    // Room 3
    {2, 181, 48, 181},     // Room 4
};

struct Label {
  double x, y, height;
  const char* text;
};
const Label kLabels[] = {
    {14, 62, 8, "Room 1"},  {143, 165, 8, "Room 2"}, {165, 40, 8, "Room 3"},
    {14, 210, 8, "Room 4"}, {85, 100, 6, "Hallway"},
};

// The home circle, where the robot starts: RP1 puts it at (89.8, 46.0) in, radius 6 in.
constexpr double kHomeX = 225, kHomeY = 114, kHomeRadius = 15;

DxfWriter make() {
  DxfWriter dxf(5);  // $INSUNITS 5 = centimetres
  dxf.add_layer("WALLS", 7);
  dxf.add_layer("DOORS", 3);
  dxf.add_layer("LABELS", 2);
  dxf.add_layer("MARKS", 1);
  for (const Rect& wall : kWalls)
    add_rectangle(dxf, "WALLS", wall);
  for (const Portal& door : kDoors)
    dxf.line("DOORS", door.x0, door.y0, door.x1, door.y1);
  for (const Label& label : kLabels)
    dxf.text("LABELS", label.x, label.y, label.height, label.text);
  dxf.circle("MARKS", kHomeX, kHomeY, kHomeRadius);
  dxf.text("MARKS", kHomeX - 9, kHomeY - 2.5, 5, "Start");
  return dxf;
}

// The world of the paper's "modified world" localization runs, which the robot's map (the
// plain arena) does not know: the island room's top stub wall is gone, and three boxes stand
// beside the hallways the test trajectory runs along, at least 5 cm clear of where the
// robot really drives (it swings up to 10 cm off the waypoint lines after each turn).
const Rect kRemovedWall = {171, 198, 198, 200};
const Rect kAddedBoxes[] = {
    {150, 90, 160, 96},    // middle hallway, against Room 3's top wall
    {236, 150, 244, 160},  // right hallway, against the outer wall
    {175, 240, 185, 246},  // top hallway, against the outer wall
};

DxfWriter make_modified() {
  DxfWriter dxf(5);
  dxf.add_layer("WALLS", 7);
  dxf.add_layer("DOORS", 3);
  for (const Rect& wall : kWalls) {
    if (wall.x0 != kRemovedWall.x0 || wall.y0 != kRemovedWall.y0)
      add_rectangle(dxf, "WALLS", wall);
  }
  for (const Rect& box : kAddedBoxes)
    add_rectangle(dxf, "WALLS", box);
  for (const Portal& door : kDoors)
    dxf.line("DOORS", door.x0, door.y0, door.x1, door.y1);
  return dxf;
}

}  // namespace trinity

}  // namespace

int main(int argc, char** argv) {
  return run_generator("hycar-make-maps", argc, argv, [](const std::filesystem::path& out) {
    trinity::make().save(out / "trinity.dxf");
    trinity::make_modified().save(out / "trinity-modified.dxf");
    make_office_map().save(out / "office.dxf");
    write_arena3d(out);
  });
}
