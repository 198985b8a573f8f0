#include "hycar/maps/ring.h"

#include <cmath>

#include "hycar/maps/plane_vector.h"

namespace hycar::maps {

RingSide side_of(const Ring& ring, const mrpt::math::TPoint2D& p, double tol) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const auto& a = ring[i];
    const auto& b = ring[j];
    if (plane::distance_to_segment(p, a, b) <= tol)
      return RingSide::On;
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      in = !in;
  }
  return in ? RingSide::Inside : RingSide::Outside;
}

double ring_area(const Ring& ring) {
  double a2 = 0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    a2 += ring[j].x * ring[i].y - ring[i].x * ring[j].y;
  return std::abs(a2) / 2;
}

double ring_perimeter(const Ring& ring) {
  double length = 0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    length += plane::norm(plane::minus(ring[i], ring[j]));
  return length;
}

}  // namespace hycar::maps
