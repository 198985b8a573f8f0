#include "hycar/maps/axis_grids.h"

#include <algorithm>
#include <map>
#include <set>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TSegment2D;
using namespace plane;

constexpr std::size_t kMinLines = 8;
constexpr int kCrossings = 3;

// Whether a and b cross with the crossing inside both, a tenth of each one's length from its
// ends.
bool cross_through(const TSegment2D& a, const TSegment2D& b) {
  const auto da = minus(a.point2, a.point1), db = minus(b.point2, b.point1);
  const double denom = cross(da, db);
  if (std::abs(denom) < 1e-12 * norm(da) * norm(db))
    return false;
  const auto r = minus(b.point1, a.point1);
  const double t = cross(r, db) / denom, u = cross(r, da) / denom;
  return t > 0.1 && t < 0.9 && u > 0.1 && u < 0.9;
}

bool is_grid(const std::vector<TSegment2D>& lines) {
  if (lines.size() < kMinLines)
    return false;
  const SegmentGrid grid(lines, 1.0);
  std::size_t crossed = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    int n = 0;
    for (const std::size_t j : grid.near(lines[i], 0.0)) {
      if (j != i && cross_through(lines[i], lines[j]) && ++n >= kCrossings)
        break;
    }
    crossed += n >= kCrossings ? 1 : 0;
  }
  return 2 * crossed >= lines.size();
}

}  // namespace

void drop_axis_grids(DxfDrawing& d) {
  std::set<std::string> by_content;
  for (const LayerRole& r : d.layer_roles) {
    if (r.source == RoleSource::Content)
      by_content.insert(r.layer);
  }
  std::map<std::string, std::vector<TSegment2D>> lines;
  for (const Path& p : d.walls) {
    if (by_content.count(p.layer) && !p.closed && p.points.size() == 2)
      lines[p.layer].push_back({p.points.front(), p.points.back()});
  }
  for (const auto& entry : lines) {
    // A name, not a structured binding: clang 14 (the sanitizer trees) captures no binding.
    const std::string& layer = entry.first;
    if (!is_grid(entry.second))
      continue;
    const auto before = d.walls.size();
    d.walls.erase(std::remove_if(d.walls.begin(), d.walls.end(),
                                 [&](const Path& p) { return p.layer == layer; }),
                  d.walls.end());
    d.warnings.push_back("layer " + layer + ": " + std::to_string(before - d.walls.size()) +
                         " lines crossing each other through, an axis grid, left out of the walls");
  }
}

}  // namespace hycar::maps
