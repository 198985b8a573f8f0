#pragma once

#include <mrpt/math/TPoint2D.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hycar::controller {

// What the HyCAR controller shows of itself in a picture of one cycle beyond its telemetry: a
// subsample of its localizer's particles and the readings its distance filter left out. It goes
// to the host as ABI version 5's drawing, never into the trace, since a video is its only use and
// the particles alone are some 4 kB a cycle. As text, one line each, either absent when empty:
//
//   particles <x> <y>; ...
//   left_out <sensor id> <beam>; ...
//
// with the particles' positions in metres (mm precision, enough to draw) and the readings
// numbered as in the host's sensor frame.
struct ControllerDrawing {
  std::vector<mrpt::math::TPoint2D> particles;
  std::vector<std::pair<int, int>> left_out;  // (sensor id, beam)

  std::string text() const;
  // The drawing `text` describes; lines it does not know are skipped, so that an empty text (a
  // controller that shows nothing) gives an empty drawing.
  static ControllerDrawing read(std::string_view text);
};

}  // namespace hycar::controller
