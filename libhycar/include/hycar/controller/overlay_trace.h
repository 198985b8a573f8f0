#pragma once

#include <mrpt/math/TPoint2D.h>

#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "hycar/deliberative/obstacle_overlay.h"

namespace hycar::controller {

// The overlay slot's content in the controller's trace, and its reader. One line per traced
// version of the overlay:
//
//   <N> cells[ grid <resolution> <x_min> <y_min>][ in <cx> <cy>; ...][ out <cx> <cy>; ...]
//
// N is the overlay's obstacle count; `in` and `out` list the grid cells (cx, cy) that entered
// and left it since the version traced before, so the trace grows with what changes, not with
// what stands. The grid's geometry (m) comes once, on the first line.

// `before`: the version traced last, on the same grid; nullptr for the first line. Costs one
// pass over the grid's cells.
std::string overlay_trace(const deliberative::ObstacleOverlay* before,
                          const deliberative::ObstacleOverlay& now);

// Rebuilds the overlay's cells from its trace lines, read in order from the first.
class OverlayTraceReader {
 public:
  using Cell = std::pair<int, int>;  // (cx, cy)

  void read(std::string_view content);

  // The cells in the overlay as of the last line, and every cell it held at some line.
  const std::set<Cell>& cells() const { return cells_; }
  const std::set<Cell>& ever() const { return ever_; }
  mrpt::math::TPoint2D centre(const Cell& c) const;
  double resolution() const { return resolution_; }

 private:
  double resolution_ = 0, x_min_ = 0, y_min_ = 0;
  std::set<Cell> cells_, ever_;
};

}  // namespace hycar::controller
