#pragma once

#include <filesystem>
#include <string>

#include "hycar/maps/dxf_writer.h"

namespace hycar::test {

// Two rooms of 2.0 x 1.5 m side by side inside 0.1 m walls, joined by a 0.8 m doorway in the
// partition (y 0.5 .. 1.3 at x 2.1 .. 2.2). Free area: 2 x 3.0 m² plus the doorway's 0.08 m².
inline constexpr double kTwoRoomsFreeArea = 6.08;
inline constexpr double kTwoRoomsDoorWidth = 0.8;

enum class WallStyle { Outline, Centerline };
enum class DoorStyle { Line, SwingArc, None };

struct TwoRooms {
  WallStyle walls = WallStyle::Outline;
  DoorStyle door = DoorStyle::Line;
  double units_per_m = 1.0;  // drawing coordinates = metres * units_per_m
  int insunits = 6;          // $INSUNITS written; -1 writes none
  bool labels = true;
};

inline void write_two_rooms(const std::filesystem::path& path, const TwoRooms& spec) {
  const double k = spec.units_per_m;
  maps::DxfWriter w(spec.insunits);
  using V = maps::DxfWriter::Vertex;
  auto rect = [&](const std::string& layer, double x0, double y0, double x1, double y1) {
    w.polyline(layer, {V{x0 * k, y0 * k}, V{x1 * k, y0 * k}, V{x1 * k, y1 * k}, V{x0 * k, y1 * k}},
               true);
  };
  if (spec.walls == WallStyle::Outline) {
    rect("WALLS", 0.0, 0.0, 4.3, 1.7);
    rect("WALLS", 0.1, 0.1, 4.2, 1.6);
    rect("WALLS", 2.1, 0.1, 2.2, 0.5);
    rect("WALLS", 2.1, 1.3, 2.2, 1.6);
  } else {
    rect("CENTER", 0.05, 0.05, 4.25, 1.65);
    w.line("CENTER", 2.15 * k, 0.05 * k, 2.15 * k, 0.5 * k);
    w.line("CENTER", 2.15 * k, 1.3 * k, 2.15 * k, 1.65 * k);
  }
  if (spec.door == DoorStyle::Line) {
    w.line("DOORS", 2.15 * k, 0.5 * k, 2.15 * k, 1.3 * k);
  } else if (spec.door == DoorStyle::SwingArc) {
    // Hinged on room B's face at the lower jamb, opened flat into room B.
    w.arc("WALLS", 2.2 * k, 0.5 * k, 0.8 * k, 0.0, 90.0);
    w.line("WALLS", 2.2 * k, 0.5 * k, 3.0 * k, 0.5 * k);
  }
  if (spec.labels) {
    w.text("LABELS", 1.0 * k, 0.8 * k, 0.1 * k, "Room A");
    w.mtext("LABELS", 3.2 * k, 1.2 * k, 0.1 * k, "{\\fArial|b1;Room} B");
  }
  w.save(path);
}

// Two parallel walls 1 m apart (y 0 and 1, x 0 .. 5), which enclose nothing, so that no
// conversion makes a map of them; with `door_line`, a door line across one end as well.
inline void write_two_lines(const std::filesystem::path& path, bool door_line = false) {
  maps::DxfWriter w(6);
  w.line("WALLS", 0, 0, 5, 0);
  w.line("WALLS", 0, 1, 5, 1);
  if (door_line)
    w.line("DOORS", 5, 0, 5, 1);
  w.save(path);
}

// A 12 x 9 m house inside 0.2 m walls, cut by a partition (x 6.0 .. 6.2) into two rooms of
// 5.8 x 8.6 m and 5.6 x 8.6 m joined by a 0.9 m doorway (y 3.5 .. 4.4), spanned by a door line.
inline constexpr double kHouseWidth = 12.0, kHouseHeight = 9.0;
inline constexpr double kHouseFreeArea = (5.8 + 5.6) * 8.6 + 0.2 * 0.9;

struct House {
  double units_per_m = 1.0;  // drawing coordinates = (metres + offset) * units_per_m
  int insunits = 6;          // $INSUNITS written; -1 writes none
  double offset_m = 0.0;     // added to x and y: where the house stands in the drawing
  std::string wall_layer = "WALLS";
};

inline void write_house(const std::filesystem::path& path, const House& spec) {
  const double k = spec.units_per_m, o = spec.offset_m;
  maps::DxfWriter w(spec.insunits);
  using V = maps::DxfWriter::Vertex;
  auto at = [&](double m) { return (m + o) * k; };
  auto rect = [&](double x0, double y0, double x1, double y1) {
    w.polyline(spec.wall_layer,
               {V{at(x0), at(y0)}, V{at(x1), at(y0)}, V{at(x1), at(y1)}, V{at(x0), at(y1)}}, true);
  };
  rect(0.0, 0.0, kHouseWidth, kHouseHeight);
  rect(0.2, 0.2, 11.8, 8.8);
  rect(6.0, 0.2, 6.2, 3.5);
  rect(6.0, 4.4, 6.2, 8.8);
  w.line("DOORS", at(6.1), at(3.5), at(6.1), at(4.4));
  w.text("LABELS", at(2.0), at(4.0), 0.2 * k, "Kitchen");
  w.text("LABELS", at(8.0), at(4.0), 0.2 * k, "Living");
  w.save(path);
}

}  // namespace hycar::test
