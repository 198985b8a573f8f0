#include "hycar/deliberative/crossing_distances.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <unordered_map>
#include <utility>

#include "hycar/deliberative/grid_astar.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/deliberative/region_router.h"

namespace hycar::deliberative {

CrossingDistances::CrossingDistances(const PlanningMap& map, const RegionRouter& router)
    : map_(&map),
      router_(&router),
      region_of_(map.topology().cell_regions()),
      rank_(map.grid().cell_count(), 0) {
  const std::size_t regions = map.topology().regions().size();
  for (std::size_t r = 0; r < regions; ++r) {
    const auto& cells = map.region_cells(static_cast<int>(r));
    for (std::size_t i = 0; i < cells.size(); ++i)
      rank_[cells[i]] = static_cast<std::uint32_t>(i);
  }
  for (std::size_t k = 0; k < router.points().size(); ++k) {
    const std::int64_t c = map.cell_at(router.points()[k]);
    point_cell_.push_back(c < 0 ? kUnreached : static_cast<std::uint32_t>(c));
    if (c >= 0)
      points_at_[static_cast<std::uint32_t>(c)].push_back(static_cast<int>(k));
  }
  fields_.resize(router.points().size());
  computed_.assign(router.points().size(), false);
}

void CrossingDistances::ensure(int point) {
  const auto k = static_cast<std::size_t>(point);
  if (computed_[k])
    return;
  computed_[k] = true;
  const PlanningMap& map = *map_;
  const maps::GridMap& g = map.grid();
  const int w = g.width(), h = g.height();
  const auto free = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && g.is_cspace_free(x, y);
  };
  using Entry = std::pair<std::uint32_t, std::uint32_t>;  // (distance, cell)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  const PortalRef& portal =
      map.portals()[static_cast<std::size_t>(router_->portal_of_point(point))];
  Field& f = fields_[k];
  f.region = {portal.region_a, portal.region_b};
  for (int s = 0; s < 2; ++s)
    f.side[s].assign(map.region_cells(f.region[s]).size(), kUnreached);
  const auto slot = [&](std::uint32_t c) -> std::uint32_t* {
    const int r = region_of_[c];
    if (r == f.region[0])
      return &f.side[0][rank_[c]];
    if (r == f.region[1])
      return &f.side[1][rank_[c]];
    return nullptr;
  };
  const std::int64_t source = map.cell_at(router_->points()[k]);
  if (source < 0 || !g.cspace_free_cells()[static_cast<std::size_t>(source)])
    return;
  std::uint32_t* d0 = slot(static_cast<std::uint32_t>(source));
  if (!d0)
    return;
  *d0 = 0;
  queue.push({0, static_cast<std::uint32_t>(source)});
  while (!queue.empty()) {
    const auto [d, c] = queue.top();
    queue.pop();
    if (d > *slot(c))
      continue;
    const int cx = static_cast<int>(c % static_cast<std::uint32_t>(w));
    const int cy = static_cast<int>(c / static_cast<std::uint32_t>(w));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !free(cx + dx, cy + dy))
          continue;
        if (dx != 0 && dy != 0 && (!free(cx + dx, cy) || !free(cx, cy + dy)))
          continue;
        const auto n = static_cast<std::uint32_t>((cy + dy) * w + cx + dx);
        const auto step = static_cast<std::uint32_t>(dx != 0 && dy != 0 ? GridAstar::kDiagonal
                                                                        : GridAstar::kStraight);
        std::uint32_t* nd = slot(n);
        if (!nd) {
          // Outside the two regions: not expanded, but a crossing cell there is recorded.
          const auto it = points_at_.find(n);
          if (it != points_at_.end()) {
            for (int j : it->second)
              f.beyond.emplace_back(j, d + step);
          }
          continue;
        }
        if (d + step < *nd) {
          *nd = d + step;
          queue.push({*nd, n});
        }
      }
    }
  }
}

std::uint32_t CrossingDistances::between(int a, int b) const {
  std::uint32_t best = kUnreached;
  for (auto [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
    const std::uint32_t cell = point_cell_[static_cast<std::size_t>(to)];
    if (cell != kUnreached)
      best = std::min(best, distance(from, cell));
    for (const auto& [point, d] : fields_[static_cast<std::size_t>(from)].beyond) {
      if (point == to)
        best = std::min(best, d);
    }
  }
  return best;
}

std::size_t CrossingDistances::bytes() const {
  std::size_t b = (region_of_.size() + rank_.size()) * 4;
  for (const auto& f : fields_)
    b += (f.side[0].size() + f.side[1].size()) * 4;
  return b;
}

}  // namespace hycar::deliberative
