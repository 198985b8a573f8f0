#include "hycar/maps/wall_pairing.h"

#include <algorithm>
#include <cmath>

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

// Faces of one wall are drawn parallel; 3 degrees allows for walls digitised by hand.
const double kParallelSine = std::sin(3.0 * 3.14159265358979323846 / 180.0);

}  // namespace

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

double paired_length(const SegmentGrid& grid, std::size_t i, double gap,
                     const std::function<bool(std::size_t)>& counts) {
  const TSegment2D& s = grid.segments()[i];
  std::vector<std::pair<double, double>> stretches;
  for (std::size_t j : grid.near(s, gap)) {
    if (j == i || !counts(j))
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

}  // namespace hycar::maps
