#pragma once

#include <algorithm>
#include <cmath>

namespace hycar::functional {

// A ring of a sonar cone between two ranges, in grid-cell units: cell (cx, cy) has its centre at
// (cx + 0.5, cy + 0.5). half_aperture must lie in [0, pi / 2): the wedge is then the
// intersection of two half-planes, which is what makes each row one interval.
struct ConeRing {
  double x = 0, y = 0;          // apex
  double heading = 0;           // rad
  double half_aperture = 0;     // rad
  double inner = 0, outer = 0;  // 0 <= inner <= outer
};

namespace detail {

// Narrows [lo, hi] to the dx with a * dx <= b (one edge of the wedge in one row).
inline void clip_half_plane(double a, double b, double& lo, double& hi) {
  if (a > 0)
    hi = std::min(hi, b / a);
  else if (a < 0)
    lo = std::max(lo, b / a);
  else if (b < 0)
    hi = lo - 1;
}

// Visits the cells of row cy whose centre has apex-relative dx in [lo, hi].
template <class Visit>
void visit_span(double x, double lo, double hi, int cy, int width, Visit& visit) {
  const int first = std::max(0, static_cast<int>(std::ceil(x + lo - 0.5)));
  const int last = std::min(width - 1, static_cast<int>(std::floor(x + hi - 0.5)));
  for (int cx = first; cx <= last; ++cx)
    visit(cx, cy);
}

}  // namespace detail

// Calls visit(cx, cy) once for every cell of a width x height grid whose centre lies in the
// ring: inner <= distance from the apex <= outer, within half_aperture of the heading. A
// scanline: each row of the cone's bounding box costs O(1) (the interval the two edges and the
// outer circle allow, minus the inner circle's) and then one call per cell in it, so the cost is
// the cells visited plus the rows, and no cell outside the ring is ever tested. A 30 degree cone
// of 1 m at 1 cm is about 2600 cells; one cut at 0.3 m, about 240.
template <class Visit>
void for_each_cell(const ConeRing& ring, int width, int height, Visit&& visit) {
  const double e1x = std::cos(ring.heading - ring.half_aperture);
  const double e1y = std::sin(ring.heading - ring.half_aperture);
  const double e2x = std::cos(ring.heading + ring.half_aperture);
  const double e2y = std::sin(ring.heading + ring.half_aperture);
  // The rows the cone spans: its apex, its two edge ends, and the top or bottom of the circle
  // when straight up or down lies inside the wedge.
  double y_lo = std::min({0.0, ring.outer * e1y, ring.outer * e2y});
  double y_hi = std::max({0.0, ring.outer * e1y, ring.outer * e2y});
  if (e1x >= 0 && e2x <= 0)
    y_hi = ring.outer;
  if (e1x <= 0 && e2x >= 0)
    y_lo = -ring.outer;
  const int first_row = std::max(0, static_cast<int>(std::ceil(ring.y + y_lo - 0.5)));
  const int last_row = std::min(height - 1, static_cast<int>(std::floor(ring.y + y_hi - 0.5)));
  const double outer2 = ring.outer * ring.outer, inner2 = ring.inner * ring.inner;
  for (int cy = first_row; cy <= last_row; ++cy) {
    const double dy = cy + 0.5 - ring.y;
    if (dy * dy > outer2)
      continue;
    const double chord = std::sqrt(outer2 - dy * dy);
    double lo = -chord, hi = chord;
    detail::clip_half_plane(e1y, e1x * dy, lo, hi);    // left of the first edge
    detail::clip_half_plane(-e2y, -e2x * dy, lo, hi);  // right of the second
    if (lo > hi)
      continue;
    if (dy * dy >= inner2) {
      detail::visit_span(ring.x, lo, hi, cy, width, visit);
      continue;
    }
    // The inner circle cuts the row's interval into up to two pieces.
    const double hole = std::sqrt(inner2 - dy * dy);
    detail::visit_span(ring.x, lo, std::min(hi, -hole), cy, width, visit);
    detail::visit_span(ring.x, std::max(lo, hole), hi, cy, width, visit);
  }
}

}  // namespace hycar::functional
