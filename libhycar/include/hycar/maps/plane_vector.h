#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TSegment2D.h>

#include <algorithm>

#include <cmath>

namespace hycar::maps::plane {

// Points of the plane as vectors, for the wall and door geometry of a drawing in metres.
using mrpt::math::TPoint2D;

inline TPoint2D minus(const TPoint2D& a, const TPoint2D& b) {
  return {a.x - b.x, a.y - b.y};
}
inline double dot(const TPoint2D& a, const TPoint2D& b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross(const TPoint2D& a, const TPoint2D& b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(const TPoint2D& a) {
  return std::hypot(a.x, a.y);
}
inline TPoint2D unit(const TPoint2D& a) {
  const double n = norm(a);
  return n > 0 ? TPoint2D{a.x / n, a.y / n} : TPoint2D{0, 0};
}
inline TPoint2D lerp(const TPoint2D& a, const TPoint2D& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}
inline TPoint2D midpoint(const TPoint2D& a, const TPoint2D& b) {
  return {(a.x + b.x) / 2, (a.y + b.y) / 2};
}

// Distance from p to the nearest point of the segment a-b.
inline double distance_to_segment(const TPoint2D& p, const TPoint2D& a, const TPoint2D& b) {
  const TPoint2D d = minus(b, a);
  const double len2 = dot(d, d);
  const double t = len2 > 0 ? std::clamp(dot(minus(p, a), d) / len2, 0.0, 1.0) : 0.0;
  return norm(minus(p, {a.x + t * d.x, a.y + t * d.y}));
}

}  // namespace hycar::maps::plane
