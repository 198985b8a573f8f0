#include "dxf_spline.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "hycar/maps/plane_vector.h"

namespace hycar::maps::dxf {
namespace {

// Beyond this a "spline" is a damaged file: real drawings use degrees 1 to 3, rarely 5.
constexpr int kMaxDegree = 11;
// Halvings of one knot span while a chord is farther than the tolerance from the curve.
constexpr int kMaxDepth = 16;
// Past this many points a curve is refined no further: a damaged file's spline of thousands of
// spans at a kilometre's scale must not take the reader's memory.
constexpr std::size_t kMaxPoints = std::size_t{1} << 20;

struct Homogeneous {
  double x, y, w;
};

bool consistent(const SplineCurve& s) {
  const std::size_t n = s.control.size();
  if (s.degree < 1 || s.degree > kMaxDegree || n < static_cast<std::size_t>(s.degree) + 1 ||
      s.knots.size() != n + static_cast<std::size_t>(s.degree) + 1)
    return false;
  if (!s.weights.empty() && s.weights.size() != n)
    return false;
  for (const double w : s.weights) {
    if (!(w > 0.0) || !std::isfinite(w))
      return false;
  }
  for (const auto& p : s.control) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      return false;
  }
  for (std::size_t i = 0; i < s.knots.size(); ++i) {
    if (!std::isfinite(s.knots[i]) || (i > 0 && s.knots[i] < s.knots[i - 1]))
      return false;
  }
  const auto p = static_cast<std::size_t>(s.degree);
  return s.knots[n] > s.knots[p];
}

// de Boor's algorithm in homogeneous coordinates, for u in knot span k.
TPoint2D evaluate(const SplineCurve& s, std::size_t k, double u) {
  const auto p = static_cast<std::size_t>(s.degree);
  std::array<Homogeneous, kMaxDegree + 1> d;  // consistent() caps the degree
  for (std::size_t j = 0; j <= p; ++j) {
    const std::size_t i = j + k - p;
    const double w = s.weights.empty() ? 1.0 : s.weights[i];
    d[j] = {s.control[i].x * w, s.control[i].y * w, w};
  }
  for (std::size_t r = 1; r <= p; ++r) {
    for (std::size_t j = p; j >= r; --j) {
      const double t0 = s.knots[j + k - p], t1 = s.knots[j + 1 + k - r];
      const double a = t1 > t0 ? (u - t0) / (t1 - t0) : 0.0;
      d[j] = {(1 - a) * d[j - 1].x + a * d[j].x, (1 - a) * d[j - 1].y + a * d[j].y,
              (1 - a) * d[j - 1].w + a * d[j].w};
    }
  }
  return {d[p].x / d[p].w, d[p].y / d[p].w};
}

// Distance from m to the line through a and b (to a itself when they coincide).
double off_chord(const TPoint2D& a, const TPoint2D& b, const TPoint2D& m) {
  const TPoint2D ab = plane::minus(b, a), am = plane::minus(m, a);
  const double len = plane::norm(ab);
  return len < 1e-15 ? plane::norm(am) : std::abs(plane::cross(ab, am)) / len;
}

// Appends the points after a, up to and including b, of the curve on [u0, u1] in span k.
void refine(const SplineCurve& s, std::size_t k, double u0, double u1, const TPoint2D& a,
            const TPoint2D& b, double tol, int depth, std::vector<TPoint2D>& out) {
  const double um = 0.5 * (u0 + u1);
  const TPoint2D m = evaluate(s, k, um);
  if (depth < kMaxDepth && out.size() < kMaxPoints && off_chord(a, b, m) > tol) {
    refine(s, k, u0, um, a, m, tol, depth + 1, out);
    refine(s, k, um, u1, m, b, tol, depth + 1, out);
    return;
  }
  out.push_back(b);
}

// With positive weights a span lies in the convex hull of its p + 1 control points: when they
// are all within tol of the chord between its ends, so is the span, and the chord stands for it.
bool flat_span(const SplineCurve& s, std::size_t k, const TPoint2D& a, const TPoint2D& b,
               double tol) {
  const auto p = static_cast<std::size_t>(s.degree);
  for (std::size_t i = k - p; i <= k; ++i) {
    if (plane::distance_to_segment(s.control[i], a, b) > tol)
      return false;
  }
  return true;
}

std::vector<TPoint2D> curve_points(const SplineCurve& s, double tol) {
  const auto p = static_cast<std::size_t>(s.degree);
  const std::size_t n = s.control.size();
  std::vector<TPoint2D> out;
  for (std::size_t k = p; k < n; ++k) {
    const double u0 = s.knots[k], u1 = s.knots[k + 1];
    if (!(u1 > u0))
      continue;
    TPoint2D a = evaluate(s, k, u0);
    if (out.empty())
      out.push_back(a);
    const TPoint2D end = evaluate(s, k, u1);
    if (flat_span(s, k, a, end, tol)) {
      out.push_back(end);
      continue;
    }
    // A span of degree p bends at most p - 1 times: 2p samples before refining, so that an
    // S-shaped span whose middle lies on its chord is not taken for a straight one.
    const std::size_t samples = 2 * p;
    for (std::size_t i = 1; i <= samples; ++i) {
      const double ua = u0 + (u1 - u0) * static_cast<double>(i - 1) / static_cast<double>(samples);
      const double ub = u0 + (u1 - u0) * static_cast<double>(i) / static_cast<double>(samples);
      // Span k's polynomial holds up to its end: u1 itself, not a rounded sum, ends the span.
      const TPoint2D b = evaluate(s, k, i == samples ? u1 : ub);
      refine(s, k, ua, ub, a, b, tol, 0, out);
      a = b;
    }
  }
  return out;
}

}  // namespace

std::optional<std::vector<TPoint2D>> spline_points(const SplineCurve& s, double tolerance) {
  if (consistent(s))
    return curve_points(s, tolerance);
  const bool fit_ok =
      s.fit.size() >= 2 && std::all_of(s.fit.begin(), s.fit.end(), [](const TPoint2D& q) {
        return std::isfinite(q.x) && std::isfinite(q.y);
      });
  if (fit_ok)
    return s.fit;
  return std::nullopt;
}

}  // namespace hycar::maps::dxf
