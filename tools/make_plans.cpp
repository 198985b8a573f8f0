// hycar-make-plans OUTDIR: draws the corpus of real-style floor plans in tests/data/plans/ (see
// tests/data/plans/manifest.json for what each is and what a conversion must find in it).
//
// Every plan is the same small house, drawn the ways plans arrive from outside: a 10 x 8 m
// outline with 0.3 m exterior walls, a 0.15 m partition across it and one half-way along its
// south part, making rooms A (south-west), B (south-east) and C (north), joined by three 0.9 m
// doorways. What changes from plan to plan is what real plans change: layer names and their
// language, the code page and DXF version, units, single- or double-line walls, how doorways
// are drawn, an open entrance or one wider than a door, room outlines, and the clutter of
// construction drawings.
//
// The output is deterministic: the same binary always writes the same bytes.

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "generator_main.h"
#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_writer.h"

namespace {

using hycar::maps::DxfWriter;

constexpr double kWidth = 10, kHeight = 8;
constexpr double kExterior = 0.3, kInterior = 0.15;
constexpr double kDoor = 0.9;
constexpr double kPartitionY = 4.0;  // south face of the east-west partition
constexpr double kPartitionX = 5.0;  // west face of the north-south partition

enum class Axis { kX, kY };
enum class Walls { kDouble, kSingle };
// How a doorway is drawn: a swing arc with its leaf and jamb lines across the wall (as CAD door
// blocks draw it), a bare gap with only the swing arc, or a bare gap.
enum class Doorways { kSwing, kGapArc, kGap };

struct Span {
  double from, to;
};

struct Run {
  Axis axis;
  double lo;  // the run's south or west face
  double thickness;
  Span extent;
  std::vector<Span> openings = {};
  bool caps = false;  // jamb lines at the extent's ends (exterior walls meeting at corners)
};

struct Layers {
  std::string exterior, interior, door, jamb, label, window;
};

struct Plan {
  double units_per_m;
  Layers layers;
  Walls walls = Walls::kDouble;
  Doorways doorways = Doorways::kSwing;
  bool entrance = false;  // a 1 m open entrance in the south wall of room B
  // Openings wider than a door: a 2.7 m garage door in the south wall of room B and a 2.4 m
  // patio opening in the north wall of room C.
  bool wide_openings = false;
  bool front_door = false;  // a 0.9 m front door in the south wall of room A, drawn as the others
  bool windows = false;     // two windows in the north wall, on their own layer
  bool door_blocks = false;
  std::vector<std::string> labels;  // rooms A, B, C
};

std::pair<double, double> at(Axis axis, double along, double across) {
  return axis == Axis::kX ? std::pair{along, across} : std::pair{across, along};
}

class Drawing {
 public:
  Drawing(DxfWriter& dxf, const Plan& plan) : dxf_(dxf), plan_(plan) {}

  void line(const std::string& layer, Axis axis, double a0, double c0, double a1, double c1) {
    const double k = plan_.units_per_m;
    const auto [x0, y0] = at(axis, a0, c0);
    const auto [x1, y1] = at(axis, a1, c1);
    dxf_.line(layer, x0 * k, y0 * k, x1 * k, y1 * k);
  }

  // A wall as its two faces (or its centre-line), broken at openings.
  void wall(const std::string& layer, const Run& run, bool jambs) {
    std::vector<Span> pieces;
    double start = run.extent.from;
    for (const Span& o : run.openings) {
      pieces.push_back({start, o.from});
      start = o.to;
    }
    pieces.push_back({start, run.extent.to});
    const double hi = run.lo + run.thickness, mid = run.lo + run.thickness / 2;
    for (const Span& p : pieces) {
      if (plan_.walls == Walls::kSingle) {
        line(layer, run.axis, p.from, mid, p.to, mid);
        continue;
      }
      line(layer, run.axis, p.from, run.lo, p.to, run.lo);
      line(layer, run.axis, p.from, hi, p.to, hi);
    }
    if (plan_.walls == Walls::kSingle)
      return;
    if (run.caps) {
      line(layer, run.axis, run.extent.from, run.lo, run.extent.from, hi);
      line(layer, run.axis, run.extent.to, run.lo, run.extent.to, hi);
    }
    for (const Span& o : run.openings) {
      if (!jambs)
        continue;
      for (double a : {o.from, o.to}) {
        if (plan_.door_blocks) {
          const auto [x, y] = at(run.axis, a, mid);
          const double k = plan_.units_per_m;
          dxf_.insert(plan_.layers.jamb, "JAMB", x * k, y * k, 1, 1, run.axis == Axis::kX ? 0 : 90);
        } else {
          line(layer, run.axis, a, run.lo, a, hi);
        }
      }
    }
  }

  // A door hinged at (x, y) m, its leaf closed towards closed_deg and open towards open_deg
  // (90° apart); the swing arc always, the leaf only with Doorways::kSwing.
  void door(double x, double y, double closed_deg, double open_deg) {
    const double k = plan_.units_per_m;
    if (plan_.door_blocks) {
      // DOOR36 is hinged at its origin, closed along +x and open along -y.
      const bool mirrored = closed_deg == 0 && open_deg == 90;
      dxf_.insert(plan_.layers.door, "DOOR36", x * k, y * k, 1, mirrored ? -1 : 1,
                  mirrored ? 0 : closed_deg);
      return;
    }
    const bool ccw = static_cast<int>(open_deg - closed_deg + 360) % 360 == 90;
    dxf_.arc(plan_.layers.door, x * k, y * k, kDoor * k, ccw ? closed_deg : open_deg,
             ccw ? open_deg : closed_deg);
    if (plan_.doorways == Doorways::kSwing) {
      const auto [dx, dy] = direction(open_deg);
      dxf_.line(plan_.layers.door, x * k, y * k, (x + kDoor * dx) * k, (y + kDoor * dy) * k);
    }
  }

 private:
  static std::pair<double, double> direction(double deg) {
    const int d = static_cast<int>(deg) % 360;
    return d == 0     ? std::pair{1.0, 0.0}
           : d == 90  ? std::pair{0.0, 1.0}
           : d == 180 ? std::pair{-1.0, 0.0}
                      : std::pair{0.0, -1.0};
  }

  DxfWriter& dxf_;
  const Plan& plan_;
};

void define_door_blocks(DxfWriter& dxf, double k) {
  dxf.begin_block("DOOR36", 0, 0);
  dxf.arc("0", 0, 0, kDoor * k, 270, 360);
  dxf.line("0", 0, 0, 0, -kDoor * k);
  dxf.end_block();
  dxf.begin_block("JAMB", 0, 0);
  dxf.line("0", 0, -kInterior / 2 * k, 0, kInterior / 2 * k);
  dxf.end_block();
}

// The house of every plan; extras (clutter, room outlines) are added by the plans that have them.
void draw_house(DxfWriter& dxf, const Plan& plan) {
  Drawing d(dxf, plan);
  const bool jambs = plan.doorways == Doorways::kSwing;
  std::vector<Span> south, north;
  if (plan.entrance)
    south.push_back({8.0, 9.0});
  if (plan.windows)
    north = {{2.0, 3.2}, {6.0, 7.2}};
  if (plan.wide_openings) {
    south.push_back({6.0, 8.7});
    north.push_back({3.0, 5.4});
  }
  if (plan.front_door)
    south.insert(south.begin(), {1.0, 1.0 + kDoor});
  const Layers& l = plan.layers;
  d.wall(l.exterior, {Axis::kX, 0, kExterior, {0, kWidth}, south, true}, true);
  d.wall(l.exterior, {Axis::kX, kHeight - kExterior, kExterior, {0, kWidth}, north, true}, true);
  d.wall(l.exterior, {Axis::kY, 0, kExterior, {kExterior, kHeight - kExterior}}, true);
  d.wall(l.exterior, {Axis::kY, kWidth - kExterior, kExterior, {kExterior, kHeight - kExterior}},
         true);
  d.wall(
      l.interior,
      {Axis::kX, kPartitionY, kInterior, {kExterior, kWidth - kExterior}, {{1.5, 2.4}, {7.0, 7.9}}},
      jambs);
  d.wall(l.interior, {Axis::kY, kPartitionX, kInterior, {kExterior, kPartitionY}, {{1.5, 2.4}}},
         jambs);
  if (plan.doorways != Doorways::kGap) {
    // Single-line walls hinge their doors on the centre-line.
    const bool single = plan.walls == Walls::kSingle;
    d.door(1.5, kPartitionY + (single ? kInterior / 2 : 0), 0, 270);
    d.door(kPartitionX + (single ? kInterior / 2 : kInterior), 1.5, 90, 0);
    d.door(7.0, kPartitionY + (single ? kInterior / 2 : kInterior), 0, 90);
    if (plan.front_door)
      d.door(1.0, single ? kExterior / 2 : kExterior, 0, 90);
  }
  if (plan.windows) {
    for (const Span& w : north) {
      for (double y : {kHeight - kExterior, kHeight - kExterior / 2, kHeight})
        d.line(l.window, Axis::kX, w.from, y, w.to, y);
    }
  }
  const double k = plan.units_per_m;
  const double spots[3][2] = {{0.8, 1.0}, {8.0, 1.0}, {4.0, 6.0}};
  for (std::size_t i = 0; i < plan.labels.size(); ++i)
    dxf.text(l.label, spots[i][0] * k, spots[i][1] * k, 0.2 * k, plan.labels[i]);
}

// Closed outlines of the three rooms, inside their walls' centre-lines, on a room layer.
void add_room_outlines(DxfWriter& dxf, double k) {
  const std::string layer = "ROOMS";
  using V = DxfWriter::Vertex;
  const double rooms[3][4] = {{0.3, 0.3, 5.0, 4.0}, {5.15, 0.3, 9.7, 4.0}, {0.3, 4.15, 9.7, 7.7}};
  for (const auto& r : rooms) {
    dxf.polyline(layer,
                 {V{r[0] * k, r[1] * k}, V{r[2] * k, r[1] * k}, V{r[2] * k, r[3] * k},
                  V{r[0] * k, r[3] * k}},
                 true);
  }
}

// What a residential construction drawing holds besides walls, doors and labels: electrical and
// plumbing plans, dimensions, a title border, the column grid, roof lines, notes, fills, faces
// and points, each on its own layer as such drawings have them.
void add_construction_clutter(DxfWriter& dxf, double k) {
  using V = DxfWriter::Vertex;
  auto m = [k](double v) { return v * k; };
  for (const auto& [x, y] : {std::pair{1.0, 0.6}, {4.5, 3.5}, {6.0, 0.6}, {9.2, 5.0}, {2.0, 7.2}})
    dxf.circle("ELEC-PLAN", m(x), m(y), m(0.08));
  dxf.line("ELEC-PLAN", m(1.0), m(0.6), m(4.5), m(3.5));  // switch leg
  dxf.arc("ELEC-PLAN", m(6.0), m(2.5), m(1.9), 90, 180);
  dxf.circle("ELEC-LIGHT", m(2.6), m(2.1), m(0.2));
  dxf.polyline("PLUMBING",
               {V{m(8.8), m(4.4)}, V{m(9.6), m(4.4)}, V{m(9.6), m(5.0)}, V{m(8.8), m(5.0)}}, true);
  dxf.circle("PLUMBING", m(9.2), m(6.8), m(0.25));
  dxf.line("PLUMB-FIXT", m(8.8), m(4.7), m(9.6), m(4.7));
  dxf.line("HVAC", m(3.0), m(5.0), m(6.0), m(5.0));
  for (const auto& [x0, x1] : {std::pair{0.0, 10.0}, {0.0, 5.0}}) {
    const double y = x1 == 10.0 ? -1.0 : -0.6;
    dxf.line("DIMLINE", m(x0), m(y), m(x1), m(y));
    dxf.line("DIMLINE", m(x0), m(y - 0.1), m(x0), m(y + 0.4));
    dxf.line("DIMLINE", m(x1), m(y - 0.1), m(x1), m(y + 0.4));
    dxf.text("DIMLINE", m((x0 + x1) / 2), m(y + 0.05), m(0.2), x1 == 10.0 ? "32'-10\"" : "16'-5\"");
  }
  dxf.polyline("TITLE", {V{m(-2), m(-2)}, V{m(12), m(-2)}, V{m(12), m(10)}, V{m(-2), m(10)}}, true);
  dxf.text("TITLE", m(8), m(-1.8), m(0.3), "SMITH RESIDENCE - FLOOR PLAN");
  dxf.text("NOTES", m(-1.8), m(9.5), m(0.15), "ALL EXTERIOR WALLS 2X6 @ 16\" O.C.");
  for (double x : {0.15, 5.075, 9.85})
    dxf.line("GRID", m(x), m(-1.5), m(x), m(9.5));
  dxf.polyline("ROOF",
               {V{m(-0.5), m(-0.5)}, V{m(10.5), m(-0.5)}, V{m(10.5), m(8.5)}, V{m(-0.5), m(8.5)}},
               true);
  dxf.hatch_rectangle("HATCH", m(0.3), m(4.15), m(2.0), m(5.5));
  dxf.fill_rectangle("POCHE", DxfWriter::Fill::Solid, m(0), m(0), m(0.3), m(0.3));
  dxf.fill_rectangle("POCHE", DxfWriter::Fill::Solid, m(9.7), m(7.7), m(10), m(8));
  dxf.fill_rectangle("3DFACE", DxfWriter::Fill::Face3d, m(2), m(5), m(3), m(6));
  dxf.point("DEFPOINTS", m(0), m(-1));
  dxf.point("DEFPOINTS", m(10), m(-1));
  dxf.polyline("A-FURN",
               {V{m(6.0), m(5.5)}, V{m(8.0), m(5.5)}, V{m(8.0), m(6.5)}, V{m(6.0), m(6.5)}}, true);
}

const double kPerInch = 1 / 0.0254;

// One plan: the house drawn in a DXF of its own version, code page and $INSUNITS, with what
// else the plan holds.
struct PlanFile {
  const char* name;
  int insunits;
  DxfWriter::Version version;
  const char* codepage;
  Plan plan;
  void (*extra)(DxfWriter&, double units_per_m) = nullptr;
};

std::vector<PlanFile> plan_files() {
  using V = DxfWriter::Version;
  const std::vector<std::string> english = {"Living", "Kitchen", "Bedroom"};
  const Layers wall = {"WALL", "WALL", "WALL", "WALL", "TEXT", "WALL"};
  return {
      // Everything on layer 0, millimetres declared.
      {"layer0",
       4,
       V::R2000,
       "",
       {.units_per_m = 1000, .layers = {"0", "0", "0", "0", "0", "0"}, .labels = english}},
      // German layer names, Tür and Küche in Latin-1 (ANSI_1252), windows on their own layer.
      {"german",
       6,
       V::R2000,
       "ANSI_1252",
       {.units_per_m = 1,
        .layers = {"Wand", "Wand", "T\xFCr", "Wand", "Beschriftung", "Fenster"},
        .windows = true,
        .labels = {"Wohnen",
                   "K\xFC"
                   "che",
                   "Schlafen"}}},
      // R12 in Shift-JIS (ANSI_932): walls on 壁, doors on ドア, labels on 文字, no $INSUNITS,
      // millimetres.
      {"shiftjis-r12",
       -1,
       V::R12,
       "ANSI_932",
       {.units_per_m = 1000,
        .layers = {"\x95\xC7", "\x95\xC7", "\x83\x68\x83\x41", "\x95\xC7", "\x95\xB6\x8E\x9A",
                   "\x95\xC7"},
        .labels = {"\x8B\x8F\x8A\xD4", "\x91\xE4\x8F\x8A", "\x90\x51\x8E\xBA"}}},
      // Conventional AIA layers, millimetres, but no $INSUNITS.
      {"mm-no-insunits",
       -1,
       V::R2000,
       "",
       {.units_per_m = 1000,
        .layers = {"A-WALL", "A-WALL", "A-DOOR", "A-WALL", "A-ANNO-TEXT", "A-GLAZ"},
        .labels = english}},
      // A residential construction drawing in inches: exterior walls on the 2X6 lumber layer,
      // headers over the windows on 2X8, partitions on WALL, door and jamb blocks, and dozens of
      // layers of clutter.
      {"residential",
       1,
       V::R2000,
       "",
       {.units_per_m = kPerInch,
        .layers = {"2X6", "WALL", "DOOR", "JAMB", "TEXT-1", "2X8"},
        .windows = true,
        .door_blocks = true,
        .labels = {"LIVING", "KITCHEN", "BEDROOM"}},
       add_construction_clutter},
      // Single-line walls (one line per wall), doorways as gaps with swing arcs.
      {"single-line",
       6,
       V::R2000,
       "",
       {.units_per_m = 1,
        .layers = wall,
        .walls = Walls::kSingle,
        .doorways = Doorways::kGapArc,
        .labels = english}},
      // Double-line walls, doorways as gaps between wall ends with the swing arc on the wall
      // layer.
      {"gaps-with-arcs",
       6,
       V::R2000,
       "",
       {.units_per_m = 1, .layers = wall, .doorways = Doorways::kGapArc, .labels = english}},
      // Double-line walls, doorways as bare gaps.
      {"gaps-bare",
       6,
       V::R2000,
       "",
       {.units_per_m = 1, .layers = wall, .doorways = Doorways::kGap, .labels = english}},
      // Double-line walls in inches, with an open entrance to the outside.
      {"inches-open-entrance",
       1,
       V::R2000,
       "",
       {.units_per_m = kPerInch,
        .layers = {"A-WALL", "A-WALL", "A-WALL", "A-WALL", "A-ANNO", "A-WALL"},
        .entrance = true,
        .labels = english}},
      // Double-line walls with a garage door and a patio opening wider than a door, doorways and
      // a front door as gaps with the swing arc on the wall layer.
      {"garage",
       6,
       V::R2000,
       "",
       {.units_per_m = 1,
        .layers = wall,
        .doorways = Doorways::kGapArc,
        .wide_openings = true,
        .front_door = true,
        .labels = {"Living", "Garage", "Bedroom"}}},
      // Rooms as closed polylines with their label inside, single-line walls with gaps.
      {"room-outlines",
       6,
       V::R2000,
       "",
       {.units_per_m = 1,
        .layers = {"WALL", "WALL", "WALL", "WALL", "ROOMS", "WALL"},
        .walls = Walls::kSingle,
        .doorways = Doorways::kGap,
        .labels = english},
       add_room_outlines},
  };
}

void make_all(const std::filesystem::path& out) {
  for (const PlanFile& f : plan_files()) {
    DxfWriter dxf(f.insunits, f.version, f.codepage);
    if (f.plan.door_blocks)
      define_door_blocks(dxf, f.plan.units_per_m);
    draw_house(dxf, f.plan);
    if (f.extra)
      f.extra(dxf, f.plan.units_per_m);
    dxf.save(out / (std::string(f.name) + ".dxf"));
  }
}

}  // namespace

int main(int argc, char** argv) {
  return run_generator("hycar-make-plans", argc, argv, make_all);
}
