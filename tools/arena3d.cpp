// The 3-D test arena for the paper's 8 x 6 cm robot, in centimetres: two rooms 40 cm tall with a
// doorway between them; in the west room a table whose top stands 20 cm high on four legs; in
// the east room a shelf whose underside hangs 6 cm above the floor, out from the south wall, and
// a step 3 cm high. The model (arena3d.obj, metres, z up) has every piece as a closed box and a
// floor; the map (arena3d.dxf, cm) has what the robot's body meets: walls, legs, the shelf's and
// the step's footprints. The table top is not in the map: only sensors above the legs see it.
#include "arena3d.h"

#include <ostream>
#include <string>
#include <vector>

#include "hycar/core/atomic_file.h"
#include "hycar/maps/dxf_writer.h"

namespace {

struct Box {
  double x0, y0, x1, y1, z0, z1;  // cm
  bool in_map = true;             // met by the body (its footprint is on the map)
};

constexpr double kWidth = 300, kDepth = 200, kWall = 2, kHeight = 40;

const std::vector<Box> kBoxes = {
    // Outer walls.
    {0, 0, kWidth, kWall, 0, kHeight},
    {0, kDepth - kWall, kWidth, kDepth, 0, kHeight},
    {0, kWall, kWall, kDepth - kWall, 0, kHeight},
    {kWidth - kWall, kWall, kWidth, kDepth - kWall, 0, kHeight},
    // The wall between the rooms, with a doorway 30 cm wide from y = 80 to 110.
    {150, kWall, 152, 80, 0, kHeight},
    {150, 110, 152, kDepth - kWall, 0, kHeight},
    // The table: top 50 x 40 cm from 20 to 22 cm, legs 2 x 2 cm.
    {40, 120, 90, 160, 20, 22, false},
    {40, 120, 42, 122, 0, 20},
    {88, 120, 90, 122, 0, 20},
    {40, 158, 42, 160, 0, 20},
    {88, 158, 90, 160, 0, 20},
    // The shelf, 60 cm long and 15 deep, from 6 to 12 cm above the floor.
    {200, kWall, 260, kWall + 15, 6, 12},
    // The step, 3 cm high.
    {230, 130, 290, 190, 0, 3},
};

struct Label {
  double x, y;
  const char* text;
};
const Label kLabels[] = {{20, 40, "Table room"}, {170, 60, "Step room"}};

void write_obj(const std::filesystem::path& path) {
  std::string obj = "# hycar-make-maps: the 3-D test arena, metres, z up\n";
  int base = 1;
  auto vertex = [&](double x, double y, double z) {
    obj += "v " + std::to_string(x / 100) + " " + std::to_string(y / 100) + " " +
           std::to_string(z / 100) + "\n";
  };
  // A floor one centimetre beyond the walls all round: one quad, which returns no echo.
  vertex(-1, -1, 0);
  vertex(kWidth + 1, -1, 0);
  vertex(kWidth + 1, kDepth + 1, 0);
  vertex(-1, kDepth + 1, 0);
  obj += "f 1 2 3\nf 1 3 4\n";
  base += 4;
  // Each box: its eight corners, then twelve triangles facing out.
  static const int kFaces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                    {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                    {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  for (const Box& b : kBoxes) {
    for (const double z : {b.z0, b.z1}) {
      vertex(b.x0, b.y0, z);
      vertex(b.x1, b.y0, z);
      vertex(b.x1, b.y1, z);
      vertex(b.x0, b.y1, z);
    }
    for (const auto& f : kFaces) {
      obj += "f " + std::to_string(base + f[0]) + " " + std::to_string(base + f[1]) + " " +
             std::to_string(base + f[2]) + "\n";
    }
    base += 8;
  }
  hycar::write_atomically(path, [&](std::ostream& out) { out << obj; });
}

void write_dxf(const std::filesystem::path& path) {
  hycar::maps::DxfWriter dxf(5);  // $INSUNITS 5 = centimetres
  dxf.add_layer("WALLS", 7);
  dxf.add_layer("LABELS", 2);
  for (const Box& b : kBoxes) {
    if (b.in_map)
      dxf.polyline("WALLS", {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}}, true);
  }
  for (const Label& l : kLabels)
    dxf.text("LABELS", l.x, l.y, 8, l.text);
  dxf.save(path);
}

}  // namespace

void write_arena3d(const std::filesystem::path& dir) {
  write_obj(dir / "arena3d.obj");
  write_dxf(dir / "arena3d.dxf");
}
