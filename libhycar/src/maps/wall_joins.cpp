#include "hycar/maps/wall_joins.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

// How far from parallel the line met must run for the end to be a corner or a T, not the far
// side of a doorway.
const double kCrossingSine = std::sin(10.0 * 3.14159265358979323846 / 180.0);

double cross(double ax, double ay, double bx, double by) {
  return ax * by - ay * bx;
}

// Distance along the unit direction (ux, uy) from p to where that ray crosses s, if it does
// within `reach` and s runs across the ray rather than along it.
std::optional<double> ray_hit(const TPoint2D& p, double ux, double uy, const TSegment2D& s,
                              double reach) {
  const double sx = s.point2.x - s.point1.x, sy = s.point2.y - s.point1.y;
  const double slen = std::hypot(sx, sy);
  const double denom = cross(ux, uy, sx, sy);
  if (slen <= 0 || std::abs(denom) < kCrossingSine * slen)
    return std::nullopt;
  const double qx = s.point1.x - p.x, qy = s.point1.y - p.y;
  const double t = cross(qx, qy, sx, sy) / denom;  // along the ray
  const double u = cross(qx, qy, ux, uy) / denom;  // along s, 0..1
  if (t < 0 || t > reach || u < 0 || u > 1)
    return std::nullopt;
  return t;
}

}  // namespace

void join_centre_line_ends(std::vector<Path>& lines, std::size_t first_centre,
                           const DxfOptions& options) {
  const double reach = std::min(options.max_wall_thickness, options.door_min_width);
  const double eps = std::max(options.snap_tolerance, 1e-6) * 1.01;
  if (reach <= eps)
    return;
  // Each path's end segments, by index: the first lengthening moves the point the second end's
  // segment starts from, so the segment can no longer be told by its points.
  std::vector<TSegment2D> segments;
  std::vector<std::pair<std::size_t, std::size_t>> end_segments(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto pieces = lines[i].segments();
    if (!pieces.empty())
      end_segments[i] = {segments.size(), segments.size() + pieces.size() - 1};
    segments.insert(segments.end(), pieces.begin(), pieces.end());
  }
  // The lines as they were drawn (snapped): one end's lengthening does not change what another
  // end meets.
  const SegmentGrid grid(std::move(segments), std::max(reach, 0.25));
  for (std::size_t i = first_centre; i < lines.size(); ++i) {
    Path& p = lines[i];
    if (p.closed || p.points.size() < 2)
      continue;
    for (const bool back : {false, true}) {
      TPoint2D& tip = back ? p.points.back() : p.points.front();
      const TPoint2D& from = back ? p.points[p.points.size() - 2] : p.points[1];
      const double len = std::hypot(tip.x - from.x, tip.y - from.y);
      if (len <= 0)
        continue;
      const double ux = (tip.x - from.x) / len, uy = (tip.y - from.y) / len;
      const TSegment2D ray{tip, {tip.x + ux * reach, tip.y + uy * reach}};
      const std::size_t own = back ? end_segments[i].second : end_segments[i].first;
      bool joined = false;
      double nearest = std::numeric_limits<double>::infinity();
      for (const std::size_t k : grid.near(ray, eps)) {
        if (k == own)
          continue;
        const TSegment2D& s = grid.segments()[k];
        if (s.distance(tip) <= eps) {
          joined = true;
          break;
        }
        if (const auto t = ray_hit(tip, ux, uy, s, reach))
          nearest = std::min(nearest, *t);
      }
      if (joined || !std::isfinite(nearest))
        continue;
      // Past the line by half the snapping distance: the two cross, and the end, within snapping
      // distance of that line, is no wall end that a doorway could start from.
      const double to = nearest + eps / 2;
      tip = {tip.x + ux * to, tip.y + uy * to};
    }
  }
}

}  // namespace hycar::maps
