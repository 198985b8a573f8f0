#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hycar/maps/drawing_unit.h"

namespace hycar::maps {

// What a drawing without declared units tells about its scale, in drawing units.
struct UnitsEvidence {
  double width = 0;                // extent of the wall geometry along x
  double height = 0;               // and along y
  std::vector<double> openings{};  // widths of door-like openings: door lines, swing radii
};

struct UnitsGuess {
  DrawingUnit unit;
  std::string reason;  // one line: the extent, the reading, what decided it
};

// The unit among mm, cm, m, inch and foot that makes the drawing a building 3-300 m across;
// when several do, the one under which most openings are 0.6-1.2 m wide (doors), then the one
// nearest 30 m, the middle of that range on a log scale. Nothing when no unit fits. Without
// openings the choice is only as good as that prior: a 12 m house in feet reads as 39 m in
// metres, so the reason says what decided.
std::optional<UnitsGuess> guess_units(const UnitsEvidence& evidence);

}  // namespace hycar::maps
