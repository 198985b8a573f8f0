#include "hycar/maps/wall_style.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

// Faces of one wall are drawn parallel; 3 degrees allows for walls digitised by hand.
const double kParallelSine = std::sin(3.0 * 3.14159265358979323846 / 180.0);

std::vector<TSegment2D> segments_of(const std::vector<const Path*>& paths) {
  std::vector<TSegment2D> out;
  for (const Path* p : paths) {
    const auto pieces = p->segments();
    out.insert(out.end(), pieces.begin(), pieces.end());
  }
  return out;
}

// The stretch of s, as parameters along it in [0, length], that t runs beside at a distance
// of at most `gap`: empty when t is not parallel, too far, or on the same line.
std::pair<double, double> beside(const TSegment2D& s, const TSegment2D& t, double gap) {
  const double len = s.length();
  const double ux = (s.point2.x - s.point1.x) / len, uy = (s.point2.y - s.point1.y) / len;
  const double tx = t.point2.x - t.point1.x, ty = t.point2.y - t.point1.y;
  const double tlen = std::hypot(tx, ty);
  if (std::abs(ux * ty - uy * tx) > kParallelSine * tlen)
    return {0, 0};
  const TPoint2D mid{(t.point1.x + t.point2.x) / 2, (t.point1.y + t.point2.y) / 2};
  const double offset = std::abs(ux * (mid.y - s.point1.y) - uy * (mid.x - s.point1.x));
  if (offset > gap || offset < 1e-9 * std::max(1.0, len))
    return {0, 0};
  const double a = ux * (t.point1.x - s.point1.x) + uy * (t.point1.y - s.point1.y);
  const double b = ux * (t.point2.x - s.point1.x) + uy * (t.point2.y - s.point1.y);
  return {std::max(0.0, std::min(a, b)), std::min(len, std::max(a, b))};
}

// Length of s that some other segment runs beside: the union of their stretches.
double paired_length(const SegmentGrid& grid, std::size_t i, double gap) {
  const TSegment2D& s = grid.segments()[i];
  std::vector<std::pair<double, double>> stretches;
  for (std::size_t j : grid.near(s, gap)) {
    if (j == i)
      continue;
    const auto st = beside(s, grid.segments()[j], gap);
    if (st.second > st.first)
      stretches.push_back(st);
  }
  std::sort(stretches.begin(), stretches.end());
  double covered = 0, end = 0;
  for (const auto& [from, to] : stretches) {
    covered += std::max(0.0, to - std::max(from, end));
    end = std::max(end, to);
  }
  return covered;
}

LayerWallStyle style_of(const std::string& layer, const std::vector<const Path*>& paths,
                        WallStyle wanted, double max_wall_thickness) {
  const SegmentGrid grid(segments_of(paths), std::max(max_wall_thickness, 0.25));
  double total = 0, paired = 0;
  for (std::size_t i = 0; i < grid.segments().size(); ++i) {
    total += grid.segments()[i].length();
    paired += paired_length(grid, i, max_wall_thickness);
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
