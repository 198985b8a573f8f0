#include "hycar/maps/segment_grid.h"

#include "hycar/core/cell_index.h"
#include "hycar/core/input_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace hycar::maps {

// In unsigned arithmetic, which wraps: the keys of a drawing far from the origin (fuzz_dxf found
// one at 6e12 m) overflowed the signed products.
std::size_t SegmentGrid::KeyHash::operator()(const Key& k) const {
  return static_cast<std::size_t>(k.x) * 73856093U ^ static_cast<std::size_t>(k.y) * 19349663U;
}

// Every half cell along a segment is a bucket entry, so walls long enough (a drawing whose units
// or coordinates are far out: fuzz_dxf found walls 6e12 m away, which took 10 GB here) would
// take any amount of memory. 1e8 entries, some 3 GB, are 12 500 km of walls at the finest cell.
constexpr double kMaxSteps = 1e8;

SegmentGrid::SegmentGrid(std::vector<mrpt::math::TSegment2D> segments, double cell)
    : segments_(std::move(segments)), cell_(cell) {
  double steps = 0;
  for (const auto& s : segments_)
    steps += 2 * std::hypot(s.point2.x - s.point1.x, s.point2.y - s.point1.y) / cell_ + 1;
  if (!(steps <= kMaxSteps)) {
    char km[64];
    std::snprintf(km, sizeof km, "%.3g", steps * cell_ / 2 / 1000);
    throw InputError({}, std::string("the walls are ") + km +
                             " km long in all, more than any floor plan; are the drawing's units "
                             "or coordinates far out of range?");
  }
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    along(segments_[i], [&](const Key& k) {
      auto& bucket = cells_[k];
      if (bucket.empty() || bucket.back() != i)
        bucket.push_back(i);
    });
  }
}

SegmentGrid::Key SegmentGrid::key_of(double x, double y) const {
  return {cell_index(x, cell_), cell_index(y, cell_)};
}

template <class F>
void SegmentGrid::along(const mrpt::math::TSegment2D& s, F&& f) const {
  const auto& a = s.point1;
  const auto& b = s.point2;
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const auto steps = static_cast<std::size_t>(std::ceil(2 * len / cell_));
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(i) / static_cast<double>(steps);
    f(key_of(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)));
  }
}

std::vector<std::size_t> SegmentGrid::near(const mrpt::math::TSegment2D& s, double radius) const {
  // Steps of half a cell leave cells a segment only clips at a corner; one cell more of reach
  // covers them.
  const long reach = static_cast<long>(std::ceil(radius / cell_)) + 1;
  std::vector<std::size_t> out;
  along(s, [&](const Key& k) {
    for (long dx = -reach; dx <= reach; ++dx) {
      for (long dy = -reach; dy <= reach; ++dy) {
        const auto it = cells_.find({k.x + dx, k.y + dy});
        if (it != cells_.end())
          out.insert(out.end(), it->second.begin(), it->second.end());
      }
    }
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace hycar::maps
