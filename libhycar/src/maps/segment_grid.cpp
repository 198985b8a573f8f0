#include "hycar/maps/segment_grid.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace hycar::maps {

std::size_t SegmentGrid::KeyHash::operator()(const Key& k) const {
  return std::hash<long>()(k.x * 73856093L ^ k.y * 19349663L);
}

SegmentGrid::SegmentGrid(std::vector<mrpt::math::TSegment2D> segments, double cell)
    : segments_(std::move(segments)), cell_(cell) {
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    along(segments_[i], [&](const Key& k) {
      auto& bucket = cells_[k];
      if (bucket.empty() || bucket.back() != i)
        bucket.push_back(i);
    });
  }
}

SegmentGrid::Key SegmentGrid::key_of(double x, double y) const {
  return {static_cast<long>(std::floor(x / cell_)), static_cast<long>(std::floor(y / cell_))};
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
