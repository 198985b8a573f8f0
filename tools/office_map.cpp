#include "office_map.h"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "map_drawing.h"

namespace {

using hycar::maps::DxfWriter;
using map_drawing::add_dimension;
using map_drawing::add_rectangle;
using map_drawing::kQuarterBulge;
using map_drawing::Rect;
using Vertex = DxfWriter::Vertex;

// ---------------------------------------------------------------------------------------------
// Office floor. Millimetres, origin at the outer south-west corner, x east, y north.
//
//   y 30750 ┌──────────────── row N: offices 161..176, Kitchen, Archive ──────────────╮ (rounded)
//           │ ══════════════════════ corridor 2 ══════════════════════════════════════│
//           │ Lobby  │ row M2 west: 141..146, Server║cross║ row M2 east: Meeting C ...│
//           │        │─────────── spine ────────────║corr.║──────────── spine ────────│
//           │        │ row M1 west: WCs, 121..124   ║     ║ row M1 east: Meeting B ...│
//           │ ══════════════════════ corridor 1 ══════════════════════════════════════│
//     y 0   └──────────────── row S: offices 101..116, Meeting A, Storage ────────────┘
//           x 0                                                                    x 72000
namespace office {

constexpr double kWidth = 72000, kHeight = 30750;
constexpr double kExterior = 300, kInterior = 150;
constexpr double kDoor = 900;
constexpr double kCornerRadius = 3000;  // outer face of the rounded north-east corner
constexpr double kTextHeight = 300;

// Clear spans across the floor, south to north and west to east.
constexpr double kRowS0 = 300, kRowS1 = 6600;
constexpr double kCorr1Y0 = 6750, kCorr1Y1 = 8850;
constexpr double kRowM1Y0 = 9000, kRowM1Y1 = 15300;
constexpr double kRowM2Y0 = 15450, kRowM2Y1 = 21750;
constexpr double kCorr2Y0 = 21900, kCorr2Y1 = 24000;
constexpr double kRowN0 = 24150, kRowN1 = 30450;
constexpr double kLobbyX1 = 9000;                     // lobby east wall runs 9000..9150
constexpr double kCrossX0 = 35000, kCrossX1 = 37400;  // cross corridor, walls either side

struct Span {
  double from, to;
};

enum class Axis { kX, kY };  // the direction a wall runs in
enum class WallStyle { kLines, kPolyline2d, kClosedOutline };

struct WallRun {
  Axis axis;
  double center;  // y of an east-west run, x of a north-south one
  double thickness;
  Span extent;
  std::vector<Span> openings = {};
  WallStyle style = WallStyle::kLines;
  bool cap_from = false, cap_to = false;  // close a free wall end with a jamb line
  double short_at_to = 0;                 // faces stop this short of extent.to (sloppy joint)
};

// (along, across) in a run's frame to drawing coordinates.
std::pair<double, double> at(Axis axis, double along, double across) {
  return axis == Axis::kX ? std::pair{along, across} : std::pair{across, along};
}

void add_segment(DxfWriter& dxf, const WallRun& run, double a0, double c0, double a1, double c1) {
  const auto [x0, y0] = at(run.axis, a0, c0);
  const auto [x1, y1] = at(run.axis, a1, c1);
  if (run.style == WallStyle::kPolyline2d) {
    dxf.polyline2d("A-WALL", {{x0, y0}, {x1, y1}}, false);
  } else {
    dxf.line("A-WALL", x0, y0, x1, y1);
  }
}

// Draws a wall as CAD plans do: its two faces, interrupted at door openings, with jamb lines
// across the thickness where the wall stops.
void add_double_wall(DxfWriter& dxf, const WallRun& run) {
  const double lo = run.center - run.thickness / 2, hi = run.center + run.thickness / 2;
  std::vector<Span> pieces;
  double start = run.extent.from;
  for (const Span& opening : run.openings) {
    pieces.push_back({start, opening.from});
    start = opening.to;
  }
  pieces.push_back({start, run.extent.to - run.short_at_to});
  for (const Span& piece : pieces) {
    if (run.style == WallStyle::kClosedOutline) {
      const auto [x0, y0] = at(run.axis, piece.from, lo);
      const auto [x1, y1] = at(run.axis, piece.to, hi);
      add_rectangle(dxf, "A-WALL", {x0, y0, x1, y1});
      continue;
    }
    add_segment(dxf, run, piece.from, lo, piece.to, lo);
    add_segment(dxf, run, piece.from, hi, piece.to, hi);
  }
  if (run.style == WallStyle::kClosedOutline)
    return;
  for (const Span& opening : run.openings) {
    add_segment(dxf, run, opening.from, lo, opening.from, hi);
    add_segment(dxf, run, opening.to, lo, opening.to, hi);
  }
  if (run.cap_from)
    add_segment(dxf, run, run.extent.from, lo, run.extent.from, hi);
  if (run.cap_to)
    add_segment(dxf, run, run.extent.to, lo, run.extent.to, hi);
}

// A single-leaf door drawn open at 90°: the leaf line and its swing arc, on the wall layer as
// most plans have it. Angles give the leaf's direction from the hinge, closed and open.
void add_door(DxfWriter& dxf, double hinge_x, double hinge_y, double closed_deg, double open_deg) {
  const double open_rad = open_deg * std::numbers::pi / 180;
  dxf.line("A-WALL", hinge_x, hinge_y, hinge_x + kDoor * std::cos(open_rad),
           hinge_y + kDoor * std::sin(open_rad));
  const bool counter_clockwise = std::fmod(open_deg - closed_deg + 360, 360) == 90;
  dxf.arc("A-WALL", hinge_x, hinge_y, kDoor, counter_clockwise ? closed_deg : open_deg,
          counter_clockwise ? open_deg : closed_deg);
}

// The exterior wall: its outer face as a closed LWPOLYLINE and its inner face as a closed
// old-style POLYLINE, both rounded at the north-east corner. No entrance is cut in it: an opening
// to the outside would make the floor's free space unbounded for a robot map.
void add_exterior(DxfWriter& dxf) {
  const auto face = [&](double inset) {
    const double r = kCornerRadius - inset;
    const double x1 = kWidth - inset, y1 = kHeight - inset;
    return std::vector<Vertex>{
        {inset, inset}, {x1, inset}, {x1, y1 - r, kQuarterBulge}, {x1 - r, y1}, {inset, y1}};
  };
  dxf.polyline("A-WALL", face(0), true);
  dxf.polyline2d("A-WALL", face(kExterior), true);
}

// ---- furniture blocks -----------------------------------------------------------------------

void define_blocks(DxfWriter& dxf) {
  dxf.begin_block("DESK", 0, 0);
  add_rectangle(dxf, "A-FURN", {0, 0, 1600, 800});
  dxf.line("A-FURN", 500, 100, 1100, 100);  // monitor
  dxf.end_block();

  // Centred on the seat; the rounded back faces +y.
  dxf.begin_block("CHAIR", 0, 0);
  dxf.polyline("A-FURN", {{-250, -250}, {250, -250}, {250, 200, kQuarterBulge}, {-250, 200}}, true);
  dxf.end_block();

  // Nested: a desk with its chair in front, base at the desk's back-left corner.
  dxf.begin_block("WORKSTATION", 0, 0);
  dxf.insert("A-FURN", "DESK", 0, 0, 1, 1, 0);
  dxf.insert("A-FURN", "CHAIR", 800, 1150, 1, 1, 0);
  dxf.end_block();

  // Centred; chairs face the table.
  dxf.begin_block("TABLE_ROUND", 0, 0);
  dxf.circle("A-FURN", 0, 0, 450);
  for (int i = 0; i < 4; ++i) {
    const double a = i * std::numbers::pi / 2;
    dxf.insert("A-FURN", "CHAIR", 750 * std::cos(a), 750 * std::sin(a), 1, 1, i * 90.0 - 90.0);
  }
  dxf.end_block();

  dxf.begin_block("MEETING_TABLE", 0, 0);
  add_rectangle(dxf, "A-FURN", {-1200, -600, 1200, 600});
  dxf.end_block();
}

// ---- rows of rooms along the corridors ------------------------------------------------------

enum class Corridor { kNorth, kSouth };  // which side of the row the corridor is on

struct Room {
  std::string name;
  double width;  // clear; 0 takes what is left of the row
};

struct Row {
  Span x, y;  // clear extent
  Corridor corridor;
  WallStyle partitions;
  std::string label_style;
  std::vector<Room> rooms;
  std::vector<std::pair<int, double>> short_joints = {};  // partition index, gap at its north end
};

struct PlacedRoom {
  std::string name;
  Rect clear;
  Corridor corridor;
};

std::vector<Room> numbered(const std::string& prefix, int first, int count, double width) {
  std::vector<Room> rooms;
  for (int i = 0; i < count; ++i)
    rooms.push_back({prefix + std::to_string(first + i), width});
  return rooms;
}

std::vector<Room> concat(std::vector<std::vector<Room>> parts) {
  std::vector<Room> all;
  for (auto& part : parts)
    all.insert(all.end(), part.begin(), part.end());
  return all;
}

std::vector<PlacedRoom> place_rooms(const Row& row) {
  double fixed = kInterior * static_cast<double>(row.rooms.size() - 1);
  for (const Room& room : row.rooms)
    fixed += room.width;
  const double rest = row.x.to - row.x.from - fixed;
  if (rest < 2500)
    throw std::logic_error("office row leaves " + std::to_string(rest) + " mm");
  std::vector<PlacedRoom> placed;
  double x = row.x.from;
  for (const Room& room : row.rooms) {
    const double width = room.width > 0 ? room.width : rest;
    placed.push_back({room.name, {x, row.y.from, x + width, row.y.to}, row.corridor});
    x += width + kInterior;
  }
  return placed;
}

// The opening of a room's door in the corridor wall: near the room's west end.
Span door_of(const PlacedRoom& room) {
  return {room.clear.x0 + 300, room.clear.x0 + 300 + kDoor};
}

// Partitions between the rooms and the doors into them; the corridor wall itself is drawn
// once per corridor, with the openings collected here.
void add_room_row(DxfWriter& dxf, const Row& row, const std::vector<PlacedRoom>& rooms,
                  std::vector<Span>& corridor_openings) {
  for (std::size_t i = 0; i + 1 < rooms.size(); ++i) {
    double gap = 0;
    for (const auto& [index, g] : row.short_joints) {
      if (index == static_cast<int>(i))
        gap = g;
    }
    add_double_wall(dxf, {.axis = Axis::kY,
                          .center = rooms[i].clear.x1 + kInterior / 2,
                          .thickness = kInterior,
                          .extent = row.y,
                          .style = row.partitions,
                          .short_at_to = gap});
  }
  for (const PlacedRoom& room : rooms) {
    const Span door = door_of(room);
    corridor_openings.push_back(door);
    if (room.corridor == Corridor::kNorth) {
      add_door(dxf, door.from, room.clear.y1, 0, 270);  // swings south, into the room
    } else {
      add_door(dxf, door.from, room.clear.y0, 0, 90);
    }
  }
}

void label_room(DxfWriter& dxf, const PlacedRoom& room, const std::string& style) {
  const double x = room.clear.x0 + 300;
  if (room.name.starts_with("Meeting")) {
    // In the corner away from the door, clear of the table.
    const double top =
        room.corridor == Corridor::kNorth ? room.clear.y0 + 1200 : room.clear.y1 - 600;
    dxf.mtext("A-ANNO", x, top, kTextHeight, room.name + "\\P12 seats");
  } else {
    dxf.text("A-ANNO", x, room.clear.cy(), kTextHeight, room.name, style);
  }
}

// Furniture by room kind; offices alternate plain and scaled workstations so that the importer
// meets both, and the middle rows draw desks without blocks.
void furnish(DxfWriter& dxf, const PlacedRoom& room, int index) {
  const Rect& r = room.clear;
  const bool window_south = room.corridor == Corridor::kNorth && r.y0 < kCorr1Y0;
  const bool window_north = room.corridor == Corridor::kSouth && r.y1 > kCorr2Y1;
  if (room.name.starts_with("Office")) {
    const double scale = index % 3 == 2 ? 1.15 : 1.0;
    if (window_south) {
      dxf.insert("A-FURN", "WORKSTATION", r.x0 + 1000, r.y0 + 400, scale, scale, 0);
    } else if (window_north) {
      dxf.insert("A-FURN", "WORKSTATION", r.x0 + 2600, r.y1 - 400, scale, scale, 180);
    } else if (room.corridor == Corridor::kSouth) {
      add_rectangle(dxf, "A-FURN", {r.x0 + 1000, r.y1 - 1200, r.x0 + 2600, r.y1 - 400});
      dxf.insert("A-FURN", "CHAIR", r.x0 + 1800, r.y1 - 1550, 1, 1, 180);
    } else {
      dxf.insert("A-FURN", "WORKSTATION", r.x0 + 1000, r.y0 + 400, index % 2 ? 1.2 : 1.0, 1.0, 0);
    }
  } else if (room.name == "Meeting A") {
    dxf.circle("A-FURN", r.cx(), r.cy(), 900);
    for (int i = 0; i < 8; ++i) {
      const double a = i * std::numbers::pi / 4;
      dxf.circle("A-FURN", r.cx() + 1400 * std::cos(a), r.cy() + 1400 * std::sin(a), 250);
    }
  } else if (room.name == "Meeting B") {
    dxf.insert("A-FURN", "MEETING_TABLE", r.cx(), r.cy(), 1.5, 1.0, 0);
  } else if (room.name == "Meeting C") {
    dxf.insert("A-FURN", "MEETING_TABLE", r.cx(), r.cy(), 1.5, 1.0, 90);
  } else if (room.name == "Kitchen") {
    dxf.insert("A-FURN", "TABLE_ROUND", r.x0 + 2900, r.cy(), 1, 1, 45);
    dxf.insert("A-FURN", "TABLE_ROUND", r.x1 - 1700, r.cy(), 1.3, 1.3, 0);
    add_rectangle(dxf, "A-FURN", {r.x0 + 200, r.y1 - 800, r.x1 - 200, r.y1 - 200});  // counter
  } else if (room.name == "Copy / Print") {
    add_rectangle(dxf, "A-FURN", {r.x0 + 1500, r.y1 - 1400, r.x0 + 2700, r.y1 - 600});
  } else if (room.name == "Server") {
    // Raised floor under the racks.
    dxf.hatch_rectangle("A-HATCH", r.x0 + 200, r.y0 + 1000, r.x1 - 200, r.y0 + 4700);
    for (int i = 0; i < 3; ++i) {
      const double y = r.y0 + 1500 + i * 1200;
      add_rectangle(dxf, "A-FURN", {r.x0 + 600, y, r.x1 - 600, y + 600});  // racks
    }
  }
}

std::vector<Row> rows() {
  const Span full{kExterior, kWidth - kExterior};
  const Span west{kLobbyX1 + kInterior, kCrossX0 - kInterior};
  const Span east{kCrossX1 + kInterior, kWidth - kExterior};
  return {
      {full,
       {kRowS0, kRowS1},
       Corridor::kNorth,
       WallStyle::kLines,
       "Standard",
       concat({numbered("Office ", 101, 8, 3600),
               {{"Meeting A", 7200}},
               numbered("Office ", 109, 8, 3600),
               {{"Storage", 0}}}),
       {{2, 2.0}, {7, 3.0}, {12, 1.0}}},
      {west,
       {kRowM1Y0, kRowM1Y1},
       Corridor::kSouth,
       WallStyle::kLines,
       "Standard",
       concat({{{"WC Men", 3000}, {"WC Women", 3000}},
               numbered("Office ", 121, 4, 3600),
               {{"Copy / Print", 0}}})},
      {east,
       {kRowM1Y0, kRowM1Y1},
       Corridor::kSouth,
       WallStyle::kLines,
       "Standard",
       concat({{{"Meeting B", 7200}}, numbered("Office ", 125, 6, 3600), {{"Office 131", 0}}}),
       {{3, 4.0}}},
      {west,
       {kRowM2Y0, kRowM2Y1},
       Corridor::kNorth,
       WallStyle::kLines,
       "Standard",
       concat({numbered("Office ", 141, 6, 3600), {{"Server", 0}}})},
      {east,
       {kRowM2Y0, kRowM2Y1},
       Corridor::kNorth,
       WallStyle::kLines,
       "Standard",
       concat({{{"Meeting C", 7200}}, numbered("Office ", 147, 6, 3600), {{"Office 153", 0}}})},
      // Labels name a text style the drawing never defines, as plans copied between offices do.
      {full,
       {kRowN0, kRowN1},
       Corridor::kSouth,
       WallStyle::kClosedOutline,
       "ArchStyle",
       concat({numbered("Office ", 161, 8, 3600),
               {{"Kitchen", 7200}},
               numbered("Office ", 169, 8, 3600),
               {{"Archive", 0}}}),
       {{5, 3.0}}},
  };
}

// Corridor walls, the spine between the middle rows, and the walls closing the lobby and the
// cross corridor. Openings come from the rooms' doors.
void add_core_walls(DxfWriter& dxf, const std::vector<Span>& corr1_south,
                    const std::vector<Span>& corr1_north, const std::vector<Span>& corr2_south,
                    const std::vector<Span>& corr2_north) {
  const auto split = [](const std::vector<Span>& openings, double from, double to) {
    std::vector<Span> inside;
    for (const Span& o : openings) {
      if (o.from > from && o.to < to)
        inside.push_back(o);
    }
    return inside;
  };
  const double right = kWidth - kExterior;
  const double c1s = kRowS1 + kInterior / 2, c1n = kCorr1Y1 + kInterior / 2;
  const double c2s = kRowM2Y1 + kInterior / 2, c2n = kCorr2Y1 + kInterior / 2;
  add_double_wall(dxf, {.axis = Axis::kX,
                        .center = c1s,
                        .thickness = kInterior,
                        .extent = {kExterior, right},
                        .openings = corr1_south,
                        .short_at_to = 4.0});
  add_double_wall(dxf, {.axis = Axis::kX,
                        .center = c2n,
                        .thickness = kInterior,
                        .extent = {kExterior, right},
                        .openings = corr2_north});
  // The corridor walls of the middle rows stop at the lobby and at the cross corridor.
  const auto middle_row_wall = [&](double center, const std::vector<Span>& openings) {
    add_double_wall(dxf, {.axis = Axis::kX,
                          .center = center,
                          .thickness = kInterior,
                          .extent = {kLobbyX1, kCrossX0},
                          .openings = split(openings, kLobbyX1, kCrossX0),
                          .cap_from = true,
                          .cap_to = true});
    add_double_wall(dxf, {.axis = Axis::kX,
                          .center = center,
                          .thickness = kInterior,
                          .extent = {kCrossX1, right},
                          .openings = split(openings, kCrossX1, right),
                          .cap_from = true});
  };
  middle_row_wall(c1n, corr1_north);
  middle_row_wall(c2s, corr2_south);
  const double spine = kRowM1Y1 + kInterior / 2;
  add_double_wall(dxf, {.axis = Axis::kX,
                        .center = spine,
                        .thickness = kInterior,
                        .extent = {kLobbyX1 + kInterior, kCrossX0 - kInterior},
                        .style = WallStyle::kPolyline2d});
  add_double_wall(dxf, {.axis = Axis::kX,
                        .center = spine,
                        .thickness = kInterior,
                        .extent = {kCrossX1 + kInterior, right},
                        .style = WallStyle::kPolyline2d});
  for (double x : {kLobbyX1 + kInterior / 2, kCrossX0 - kInterior / 2, kCrossX1 + kInterior / 2}) {
    add_double_wall(
        dxf,
        {.axis = Axis::kY, .center = x, .thickness = kInterior, .extent = {kRowM1Y0, kRowM2Y1}});
  }
}

void add_lobby(DxfWriter& dxf) {
  const double x1 = kLobbyX1 - 1500, y0 = 12500, y1 = 18250;
  // Reception desk with a curved front facing the lobby.
  dxf.polyline("A-FURN", {{x1 - 800, y0}, {x1, y0}, {x1, y1}, {x1 - 800, y1, 0.35}}, true);
  add_rectangle(dxf, "A-FURN", {1500, 10000, 3700, 10900});  // sofas
  add_rectangle(dxf, "A-FURN", {1500, 19850, 3700, 20750});
  dxf.insert("A-FURN", "TABLE_ROUND", 2600, 12000, 0.8, 0.8, 0);
  dxf.hatch_rectangle("A-HATCH", 4200, 13500, 5500, 17250);  // carpet in front of the desk
  dxf.mtext("A-ANNO", 1200, 16000, 400, "Lobby\\PReception");
}

// A dimension drawn the old way, as lines and a text (DxfWriter writes no DIMENSION entity):
// extension lines from the measured points, the dimension line `offset` to the left of the
// direction p0 -> p1, 45° ticks, and the text beside the line's middle.
void add_dimensions(DxfWriter& dxf) {
  add_dimension(dxf, 0, 0, kWidth, 0, -1500, "72000");
  add_dimension(dxf, 0, 0, 0, kHeight, 1500, "30750");
  add_dimension(dxf, 20000, kCorr1Y0, 20000, kCorr1Y1, 800, "2100");
  add_dimension(dxf, kExterior, 0, kExterior + 3600, 0, -700, "3600");
}

DxfWriter make_map() {
  DxfWriter dxf(4);  // $INSUNITS 4 = millimetres
  dxf.add_layer("A-WALL", 7);
  dxf.add_layer("A-FURN", 8);
  dxf.add_layer("A-DIMS", 1);
  dxf.add_layer("A-HATCH", 9);
  dxf.add_layer("A-ANNO", 3);
  dxf.add_text_style("Notes");
  define_blocks(dxf);

  add_exterior(dxf);
  std::vector<Span> corr1_south, corr1_north, corr2_south, corr2_north;
  int index = 0;
  for (const Row& row : rows()) {
    const std::vector<PlacedRoom> rooms = place_rooms(row);
    const bool below_corr1 = row.y.to <= kCorr1Y0;
    const bool above_corr2 = row.y.from >= kCorr2Y1;
    std::vector<Span>& openings = below_corr1                        ? corr1_south
                                  : above_corr2                      ? corr2_north
                                  : row.corridor == Corridor::kSouth ? corr1_north
                                                                     : corr2_south;
    add_room_row(dxf, row, rooms, openings);
    for (const PlacedRoom& room : rooms) {
      label_room(dxf, room, row.label_style);
      furnish(dxf, room, index++);
    }
  }
  add_core_walls(dxf, corr1_south, corr1_north, corr2_south, corr2_north);
  add_lobby(dxf);
  dxf.text("A-ANNO", 20000, kCorr1Y0 + 900, kTextHeight, "Corridor");
  dxf.text("A-ANNO", 50000, kCorr2Y0 + 900, kTextHeight, "Corridor");
  dxf.text("A-ANNO", kCrossX0 + 500, (kRowM1Y0 + kRowM2Y1) / 2, kTextHeight, "Corridor");
  add_dimensions(dxf);
  return dxf;
}

}  // namespace office

}  // namespace

DxfWriter make_office_map() {
  return office::make_map();
}
