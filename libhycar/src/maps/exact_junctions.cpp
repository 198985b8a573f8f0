#include "hycar/maps/exact_junctions.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "hycar/maps/plane_vector.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;
using Point = CGAL::Epick::Point_2;

double rounding_at(const TPoint2D& p) {
  return 1e-9 * std::max({1.0, std::abs(p.x), std::abs(p.y)});
}

// Where along s (0..1, exclusive) the end p lies within a rounding without being on it exactly.
std::optional<double> near_interior(const TSegment2D& s, const TPoint2D& p) {
  if (p == s.point1 || p == s.point2)
    return std::nullopt;
  const TPoint2D d = plane::minus(s.point2, s.point1);
  const double len2 = plane::dot(d, d);
  if (len2 <= 0)
    return std::nullopt;
  const double t = plane::dot(plane::minus(p, s.point1), d) / len2;
  if (t <= 0 || t >= 1 || plane::distance_to_segment(p, s.point1, s.point2) > rounding_at(p))
    return std::nullopt;
  if (CGAL::collinear(Point(s.point1.x, s.point1.y), Point(s.point2.x, s.point2.y),
                      Point(p.x, p.y)))
    return std::nullopt;
  return t;
}

}  // namespace

std::vector<TSegment2D> split_at_near_ends(const std::vector<TSegment2D>& segments) {
  const SegmentGrid grid(segments, 1.0);
  // For each segment, the ends of others near its interior, by where along it they lie.
  std::vector<std::vector<std::pair<double, TPoint2D>>> cuts(segments.size());
  bool any = false;
  for (const TSegment2D& s : segments) {
    for (const TPoint2D& p : {s.point1, s.point2}) {
      const double r = rounding_at(p);
      for (const std::size_t k : grid.near({p, p}, r)) {
        if (const auto t = near_interior(segments[k], p)) {
          cuts[k].emplace_back(*t, p);
          any = true;
        }
      }
    }
  }
  if (!any)
    return segments;
  std::vector<TSegment2D> out;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    auto& c = cuts[k];
    if (c.empty()) {
      out.push_back(segments[k]);
      continue;
    }
    std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    TPoint2D from = segments[k].point1;
    for (const auto& [t, p] : c) {
      if (p != from)
        out.emplace_back(from, p);
      from = p;
    }
    out.emplace_back(from, segments[k].point2);
  }
  return out;
}

}  // namespace hycar::maps
