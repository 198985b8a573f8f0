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

// The unit among mm, cm, dm, m, inch and foot that makes the drawing a building 3-300 m across;
// when several do, the one under which most openings are 0.6-1.2 m wide (doors), then the one
// nearest 30 m, the middle of that range on a log scale. Nothing when no unit fits. Without
// openings the choice is only as good as that prior: a 12 m house in feet reads as 39 m in
// metres, so the reason says what decided.
std::optional<UnitsGuess> guess_units(const UnitsEvidence& evidence);

// The unit the drawing is in when its header's is not: when the header makes the walls less
// than 1 m across (a large extent is no evidence: one stray line makes it so), or when at least 10
// door-like openings, four fifths of them, are door-wide (0.6-1.2 m) in another unit and none in
// the header's. It is the unit that makes a building 3-1000 m across (several floors side by side)
// with most door-wide openings, then the one nearest 30 m. The header is one piece of evidence
// among the doors and the size; nothing when it stands.
std::optional<UnitsGuess> overrule_header(DrawingUnit header, const UnitsEvidence& evidence);

}  // namespace hycar::maps
