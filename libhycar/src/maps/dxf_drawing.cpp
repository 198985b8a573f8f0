#include "hycar/maps/dxf_drawing.h"

namespace hycar::maps {

std::vector<mrpt::math::TSegment2D> Path::segments() const {
  std::vector<mrpt::math::TSegment2D> out;
  const std::size_t n = points.size();
  const std::size_t edges = closed ? n : n - 1;
  for (std::size_t i = 0; n > 0 && i < edges; ++i) {
    const auto& a = points[i];
    const auto& b = points[(i + 1) % n];
    if (a != b)
      out.emplace_back(a, b);
  }
  return out;
}

std::vector<mrpt::math::TSegment2D> segments_of(const std::vector<const Path*>& paths) {
  std::vector<mrpt::math::TSegment2D> out;
  for (const Path* p : paths) {
    const auto pieces = p->segments();
    out.insert(out.end(), pieces.begin(), pieces.end());
  }
  return out;
}

std::vector<mrpt::math::TSegment2D> segments_of(const std::vector<Path>& paths) {
  std::vector<const Path*> all;
  for (const Path& p : paths)
    all.push_back(&p);
  return segments_of(all);
}

}  // namespace hycar::maps
