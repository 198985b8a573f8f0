#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TSegment2D.h>

#include <algorithm>
#include <limits>
#include <vector>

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

// The point of the segment a-b nearest to p.
inline TPoint2D nearest_on_segment(const TPoint2D& p, const TPoint2D& a, const TPoint2D& b) {
  const TPoint2D d = minus(b, a);
  const double len2 = dot(d, d);
  const double t = len2 > 0 ? std::clamp(dot(minus(p, a), d) / len2, 0.0, 1.0) : 0.0;
  return {a.x + t * d.x, a.y + t * d.y};
}

// Distance from p to the nearest point of the segment a-b.
inline double distance_to_segment(const TPoint2D& p, const TPoint2D& a, const TPoint2D& b) {
  return norm(minus(p, nearest_on_segment(p, a, b)));
}

// Whether segments a and b share a point; collinear segments do where their spans overlap.
inline bool segments_meet(const mrpt::math::TSegment2D& a, const mrpt::math::TSegment2D& b) {
  const TPoint2D da = minus(a.point2, a.point1), db = minus(b.point2, b.point1);
  const double o1 = cross(da, minus(b.point1, a.point1)), o2 = cross(da, minus(b.point2, a.point1));
  const double o3 = cross(db, minus(a.point1, b.point1)), o4 = cross(db, minus(a.point2, b.point1));
  if (o1 == 0 && o2 == 0) {
    const double t1 = dot(minus(b.point1, a.point1), da), t2 = dot(minus(b.point2, a.point1), da);
    return std::max(t1, t2) >= 0 && std::min(t1, t2) <= dot(da, da);
  }
  return ((o1 <= 0 && o2 >= 0) || (o1 >= 0 && o2 <= 0)) &&
         ((o3 <= 0 && o4 >= 0) || (o3 >= 0 && o4 <= 0));
}

// The bounding box of points added to it; empty until the first.
struct Box {
  TPoint2D min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  TPoint2D max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  void add(const TPoint2D& p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y)};
  }
  bool empty() const { return min.x > max.x; }
  // Within the box grown by `pad` on every side, its edges included.
  bool holds(const TPoint2D& p, double pad = 0) const {
    return p.x >= min.x - pad && p.x <= max.x + pad && p.y >= min.y - pad && p.y <= max.y + pad;
  }
};

inline Box box_of(const std::vector<TPoint2D>& points) {
  Box b;
  for (const auto& p : points)
    b.add(p);
  return b;
}

}  // namespace hycar::maps::plane
