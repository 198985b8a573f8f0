#include "hycar/deliberative/reachable.h"

namespace hycar::deliberative {

std::vector<std::uint8_t> reachable_cells(const PlanningMap& map,
                                          const mrpt::math::TPoint2D& from) {
  const maps::GridMap& g = map.grid();
  std::vector<std::uint8_t> reached(g.cell_count(), 0);
  const std::int64_t start = map.cell_at(from);
  if (start < 0 || !map.passable(static_cast<std::size_t>(start), nullptr))
    return reached;
  std::vector<std::uint32_t> queue{static_cast<std::uint32_t>(start)};
  reached[static_cast<std::size_t>(start)] = 1;
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const int cx = static_cast<int>(queue[k] % static_cast<std::uint32_t>(g.width()));
    const int cy = static_cast<int>(queue[k] / static_cast<std::uint32_t>(g.width()));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !g.inside(cx + dx, cy + dy))
          continue;
        const auto n = static_cast<std::size_t>(g.index(cx + dx, cy + dy));
        if (reached[n] || !map.passable(n, nullptr))
          continue;
        reached[n] = 1;
        queue.push_back(static_cast<std::uint32_t>(n));
      }
    }
  }
  return reached;
}

}  // namespace hycar::deliberative
