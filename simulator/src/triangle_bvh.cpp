#include "simrob3d/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace simrob3d {

namespace {

double coord(const ModelPoint& p, int axis) {
  return axis == 0 ? p.x : axis == 1 ? p.y : p.z;
}

double centre(const ModelTriangle& t, int axis) {
  return coord(t.p[0], axis) + coord(t.p[1], axis) + coord(t.p[2], axis);
}

// Möller–Trumbore: the distance along `d` at which the ray meets the triangle, or infinity.
double hit(const ModelTriangle& t, const mrpt::math::TPoint3D& o, const mrpt::math::TPoint3D& d) {
  const double e1x = t.p[1].x - t.p[0].x, e1y = t.p[1].y - t.p[0].y, e1z = t.p[1].z - t.p[0].z;
  const double e2x = t.p[2].x - t.p[0].x, e2y = t.p[2].y - t.p[0].y, e2z = t.p[2].z - t.p[0].z;
  const double px = d.y * e2z - d.z * e2y, py = d.z * e2x - d.x * e2z, pz = d.x * e2y - d.y * e2x;
  const double det = e1x * px + e1y * py + e1z * pz;
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (std::abs(det) < 1e-15)
    return inf;
  const double inv = 1.0 / det;
  const double tx = o.x - t.p[0].x, ty = o.y - t.p[0].y, tz = o.z - t.p[0].z;
  const double u = (tx * px + ty * py + tz * pz) * inv;
  if (u < 0 || u > 1)
    return inf;
  const double qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
  const double v = (d.x * qx + d.y * qy + d.z * qz) * inv;
  if (v < 0 || u + v > 1)
    return inf;
  const double s = (e2x * qx + e2y * qy + e2z * qz) * inv;
  return s >= 0 ? s : inf;
}

}  // namespace

TriangleBvh::TriangleBvh(std::vector<ModelTriangle> triangles, std::size_t leaf_size)
    : triangles_(std::move(triangles)),
      leaf_size_(static_cast<std::uint32_t>(std::max<std::size_t>(1, leaf_size))) {
  if (!triangles_.empty())
    build(0, static_cast<std::uint32_t>(triangles_.size()));
}

std::uint32_t TriangleBvh::build(std::uint32_t first, std::uint32_t count) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  Box box{{{1e300, 1e300, 1e300}}, {{-1e300, -1e300, -1e300}}};
  for (std::uint32_t i = first; i < first + count; ++i) {
    for (const auto& p : triangles_[i].p) {
      for (int a = 0; a < 3; ++a) {
        box.lo[a] = std::min(box.lo[a], coord(p, a));
        box.hi[a] = std::max(box.hi[a], coord(p, a));
      }
    }
  }
  nodes_[index].box = box;
  if (count <= leaf_size_) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Split at the median along the box's longest side.
  int axis = 0;
  for (int a = 1; a < 3; ++a) {
    if (box.hi[a] - box.lo[a] > box.hi[axis] - box.lo[axis])
      axis = a;
  }
  const auto begin = triangles_.begin() + first, middle = begin + count / 2;
  std::nth_element(begin, middle, begin + count, [axis](const auto& a, const auto& b) {
    return centre(a, axis) < centre(b, axis);
  });
  build(first, count / 2);
  const std::uint32_t right = build(first + count / 2, count - count / 2);
  nodes_[index].right = right;
  return index;
}

double TriangleBvh::ray(const mrpt::math::TPoint3D& from, const mrpt::math::TPoint3D& dir,
                        double max_range) const {
  double best = max_range;
  if (nodes_.empty())
    return best;
  const double inv[3] = {1 / dir.x, 1 / dir.y, 1 / dir.z};
  const double o[3] = {from.x, from.y, from.z};
  // The slab test: where the ray enters the box, or infinity when it misses it or enters it
  // beyond the best hit so far.
  constexpr double inf = std::numeric_limits<double>::infinity();
  auto entry = [&](const Box& b) {
    double t0 = 0, t1 = best;
    for (int a = 0; a < 3; ++a) {
      double near = (b.lo[a] - o[a]) * inv[a], far = (b.hi[a] - o[a]) * inv[a];
      if (near > far)
        std::swap(near, far);
      // A direction parallel to the slab gives NaN for a ray on its face: treat as inside.
      if (!(near <= far))
        continue;
      t0 = std::max(t0, near);
      t1 = std::min(t1, far);
      if (t0 > t1)
        return inf;
    }
    return t0;
  };
  if (entry(nodes_[0].box) == inf)
    return best;
  // Nodes to visit with where the ray enters them: one entered beyond a hit found since it was
  // pushed is skipped.
  struct Pending {
    std::uint32_t node;
    double enters;
  };
  Pending stack[64];
  int top = 0;
  stack[top++] = {0, 0.0};
  while (top > 0) {
    const auto [at, enters] = stack[--top];
    if (enters > best)
      continue;
    const Node& node = nodes_[at];
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
        best = std::min(best, hit(triangles_[i], from, dir));
      continue;
    }
    // The nearer child first, so that its hit prunes the other.
    const double left = entry(nodes_[at + 1].box), right = entry(nodes_[node.right].box);
    const std::uint32_t first = left <= right ? at + 1 : node.right;
    const std::uint32_t second = left <= right ? node.right : at + 1;
    if (std::max(left, right) != inf)
      stack[top++] = {second, std::max(left, right)};
    if (std::min(left, right) != inf)
      stack[top++] = {first, std::min(left, right)};
  }
  return best;
}

double TriangleBvh::box_distance(const Box& b, const mrpt::math::TPoint3D& p) {
  const double q[3] = {p.x, p.y, p.z};
  double sum = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = std::max({b.lo[a] - q[a], 0.0, q[a] - b.hi[a]});
    sum += d * d;
  }
  return std::sqrt(sum);
}

mrpt::math::TPoint3D closest_point(const ModelTriangle& t, const mrpt::math::TPoint3D& p) {
  using P = mrpt::math::TPoint3D;
  const P a{t.p[0].x, t.p[0].y, t.p[0].z}, b{t.p[1].x, t.p[1].y, t.p[1].z},
      c{t.p[2].x, t.p[2].y, t.p[2].z};
  auto dot = [](const P& u, const P& v) { return u.x * v.x + u.y * v.y + u.z * v.z; };
  const P ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
    return a;
  const P bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + ab * (d1 / (d1 - d3));
  const P cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace simrob3d
