#include "hycar/maps/wall_style.h"

#include "hycar/maps/wall_pairing.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TSegment2D;

LayerWallStyle style_of(const std::string& layer, const std::vector<const Path*>& paths,
                        WallStyle wanted, double max_wall_thickness) {
  const SegmentGrid grid(segments_of(paths), std::max(max_wall_thickness, 0.25));
  double total = 0, paired = 0;
  for (std::size_t i = 0; i < grid.segments().size(); ++i) {
    total += grid.segments()[i].length();
    paired += paired_length(grid, i, max_wall_thickness, [](std::size_t) { return true; });
  }
  LayerWallStyle s{.layer = layer, .segments = grid.segments().size()};
  s.paired_fraction = total > 0 ? paired / total : 0.0;
  if (wanted != WallStyle::Auto)
    s.style = wanted;
  else
    s.style = s.paired_fraction >= 0.5 ? WallStyle::Double : WallStyle::Single;
  return s;
}

}  // namespace

const std::vector<std::string>& wall_style_choices() {
  static const std::vector<std::string> choices{"auto", "double", "single"};
  return choices;
}

const std::string& name_of(WallStyle style) {
  return wall_style_choices().at(static_cast<std::size_t>(style));
}

std::vector<LayerWallStyle> wall_styles_of(const std::vector<Path>& walls, WallStyle wanted,
                                           double max_wall_thickness) {
  std::map<std::string, std::vector<const Path*>> by_layer;
  for (const Path& p : walls)
    by_layer[p.layer].push_back(&p);
  std::vector<LayerWallStyle> out;
  for (const auto& [layer, paths] : by_layer)
    out.push_back(style_of(layer, paths, wanted, max_wall_thickness));
  return out;
}

}  // namespace hycar::maps
