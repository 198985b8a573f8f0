#pragma once

// A DXF SPLINE is a NURBS curve: its degree, knot vector, weighted control points, and
// sometimes the fit points it was drawn through. Private to the map reader, which turns each
// into a polyline the way it turns arcs into chords.

#include <mrpt/math/TPoint2D.h>

#include <optional>
#include <vector>

namespace hycar::maps::dxf {

using mrpt::math::TPoint2D;

struct SplineCurve {
  int degree = 3;
  std::vector<double> knots{};
  std::vector<TPoint2D> control{};
  std::vector<double> weights{};  // one per control point; empty means all 1
  std::vector<TPoint2D> fit{};    // the points a fit-only spline passes through
  bool closed = false;
};

// The curve as points no farther than tolerance from it between neighbours, ends included.
// A spline without a consistent knot vector falls back to its fit points, joined by straight
// lines. Empty when it has neither (the caller counts it as unreadable).
std::optional<std::vector<TPoint2D>> spline_points(const SplineCurve& s, double tolerance);

}  // namespace hycar::maps::dxf
