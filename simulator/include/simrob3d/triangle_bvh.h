#pragma once

#include <mrpt/math/TPoint3D.h>

#include <array>
#include <cstdint>
#include <vector>

#include "simrob3d/model_import.h"

namespace simrob3d {

// A bounding-volume hierarchy over a model's triangles, for the rays of 3-D sensing: each ray
// visits only the boxes it crosses. Not MRPT's scene ray tracing: in MRPT 2.5,
// CSetOfTriangles::traceRay throws on every triangle (tests/bench/sensing_3d_bench.cpp counts
// them, and times this against testing every triangle). Not Embree: a new dependency for models
// of a few thousand triangles, which this casts in well under the cycle's budget.
class TriangleBvh {
 public:
  // Leaves hold up to `leaf_size` triangles (a leaf_size of at least their number: one leaf,
  // each ray against every triangle).
  explicit TriangleBvh(std::vector<ModelTriangle> triangles, std::size_t leaf_size = 4);

  // Distance along the unit direction `dir` from `from` to the first triangle it meets, either
  // face, up to `max_range`; max_range when none is nearer.
  double ray(const mrpt::math::TPoint3D& from, const mrpt::math::TPoint3D& dir,
             double max_range) const;

  // The distance from `from` to the nearest triangle point that `inside` accepts, among each
  // triangle's own nearest point to `from`, up to `max_range`; max_range when none is nearer.
  // Boxes (lo, hi corners) that `may_hold` rules out are not opened.
  template <class Inside, class MayHold>
  double nearest_point(const mrpt::math::TPoint3D& from, double max_range, const Inside& inside,
                       const MayHold& may_hold) const;

  std::size_t size() const { return triangles_.size(); }

 private:
  struct Box {
    std::array<double, 3> lo, hi;
  };
  struct Node {
    Box box;
    std::uint32_t first = 0, count = 0;  // a leaf's triangles, or count 0 and ...
    std::uint32_t right = 0;             // ... its children: this + 1 and right
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count);
  static double box_distance(const Box& b, const mrpt::math::TPoint3D& p);

  std::vector<ModelTriangle> triangles_;
  std::uint32_t leaf_size_;
  std::vector<Node> nodes_;
};

// The point of `t` nearest to `p` (Ericson, Real-Time Collision Detection, 5.1.5).
mrpt::math::TPoint3D closest_point(const ModelTriangle& t, const mrpt::math::TPoint3D& p);

template <class Inside, class MayHold>
double TriangleBvh::nearest_point(const mrpt::math::TPoint3D& from, double max_range,
                                  const Inside& inside, const MayHold& may_hold) const {
  double best = max_range;
  if (nodes_.empty())
    return best;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t at = stack[--top];
    const Node& node = nodes_[at];
    if (box_distance(node.box, from) >= best || !may_hold(node.box.lo, node.box.hi))
      continue;
    if (node.count == 0) {
      stack[top++] = node.right;
      stack[top++] = at + 1;
      continue;
    }
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      const auto q = closest_point(triangles_[i], from);
      const double d = (q - from).norm();
      if (d < best && inside(q))
        best = d;
    }
  }
  return best;
}

}  // namespace simrob3d
