#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hycar::maps {

struct Path;

// How a layer draws its walls: both faces of every wall (double lines, the wall body between
// them), or one line along the middle of every wall (single lines, to be given [dxf]
// wall_thickness). Auto asks for a decision per layer from what the layer holds.
enum class WallStyle { Auto, Double, Single };

// The spellings of [dxf] wall_style, in the enum's order.
const std::vector<std::string>& wall_style_choices();
const std::string& name_of(WallStyle style);

// What one wall layer was taken for, and the evidence: the share of its line length that runs
// beside a parallel line of the same layer closer than [dxf] max_wall_thickness (the other
// face of the same wall).
struct LayerWallStyle {
  std::string layer;
  WallStyle style = WallStyle::Double;
  std::size_t segments = 0;
  double paired_fraction = 0;
};

// One entry per layer of `walls`, in layer-name order. `wanted` other than Auto is taken for
// every layer (the fraction is still measured). Auto takes a layer for double lines when at
// least half its length is paired: real double-line plans pair nearly all of it (jambs and
// caps are the rest), single-line plans next to none (rooms are wider than any wall).
std::vector<LayerWallStyle> wall_styles_of(const std::vector<Path>& walls, WallStyle wanted,
                                           double max_wall_thickness);

}  // namespace hycar::maps
