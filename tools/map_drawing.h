#pragma once

// What the blueprint generators of tools/ draw with, in the drawing's own units.

#include <cmath>
#include <numbers>
#include <string>

#include "hycar/maps/dxf_writer.h"

namespace map_drawing {

// Bulge of a quarter-circle segment: tan(90° / 4), bending counter-clockwise.
inline const double kQuarterBulge = std::tan(std::numbers::pi / 8);

struct Rect {
  double x0, y0, x1, y1;
  double cx() const { return (x0 + x1) / 2; }
  double cy() const { return (y0 + y1) / 2; }
};

inline void add_rectangle(hycar::maps::DxfWriter& dxf, const std::string& layer, const Rect& r) {
  dxf.polyline(layer, {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}, true);
}

// A drawn dimension on layer A-DIMS: extension lines, ticks, the dimension line `offset` to the
// left of x0,y0 -> x1,y1 (right when negative), and its text.
void add_dimension(hycar::maps::DxfWriter& dxf, double x0, double y0, double x1, double y1,
                   double offset, const std::string& text);

}  // namespace map_drawing
