#include "hycar/deliberative/hierarchical_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "hycar/deliberative/path_finishing.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

using mrpt::math::TPoint2D;

namespace {

using Clock = std::chrono::steady_clock;

double segment_distance(const TPoint2D& p, const TPoint2D& a, const TPoint2D& b) {
  const double vx = b.x - a.x, vy = b.y - a.y;
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0 ? ((p.x - a.x) * vx + (p.y - a.y) * vy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * vx), p.y - (a.y + t * vy));
}

// The cost of the cheapest 8-connected move sequence over (dx, dy) cells on an empty grid, in
// the search's integer units.
std::int64_t octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return GridAstar::kStraight * std::max(dx, dy) +
         (GridAstar::kDiagonal - GridAstar::kStraight) * std::min(dx, dy);
}

}  // namespace

HierarchicalPlanner::HierarchicalPlanner(const PlannerOptions& options,
                                         std::shared_ptr<const PlanningMap> map)
    : GlobalPlanner(std::move(map), options.shortcut),
      options_(options),
      router_(*map_, options.route_cost_kind(),
              options.portal_point_spacing_radii * map_->grid().robot_radius()),
      astar_(map_->grid().width(), map_->grid().height()),
      region_stage_(map_->topology().regions().size(), -1),
      margin_generation_of_(map_->grid().cell_count(), 0),
      margin_stage_(map_->grid().cell_count(), 0) {
  const maps::GridMap& g = map_->grid();
  const double margin = options.portal_margin_radii * g.robot_radius();
  for (const PortalRef& portal : map_->portals()) {
    auto& cells = portal_margin_cells_.emplace_back();
    if (margin <= 0)
      continue;
    const auto& s = portal.segment;
    const int x0 = std::max(0, g.cell_x(std::min(s.point1.x, s.point2.x) - margin));
    const int x1 = std::min(g.width() - 1, g.cell_x(std::max(s.point1.x, s.point2.x) + margin));
    const int y0 = std::max(0, g.cell_y(std::min(s.point1.y, s.point2.y) - margin));
    const int y1 = std::min(g.height() - 1, g.cell_y(std::max(s.point1.y, s.point2.y) + margin));
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        if (g.is_cspace_free(cx, cy) &&
            segment_distance(g.cell_center(cx, cy), s.point1, s.point2) <= margin)
          cells.push_back(static_cast<std::uint32_t>(g.index(cx, cy)));
      }
    }
  }
}

void HierarchicalPlanner::mark_route(const RegionRoute& route, const TPoint2D& goal) {
  for (int r : last_route_regions_)
    region_stage_[static_cast<std::size_t>(r)] = -1;
  // A region the route visits twice keeps its later stage: the nearer the goal, the smaller
  // the estimate, the less a wrong one misleads.
  for (std::size_t i = 0; i < route.regions.size(); ++i)
    region_stage_[static_cast<std::size_t>(route.regions[i])] = static_cast<int>(i);
  last_route_regions_ = route.regions;

  if (++margin_generation_ == 0) {  // wrapped: stale stamps could match again
    std::fill(margin_generation_of_.begin(), margin_generation_of_.end(), 0);
    margin_generation_ = 1;
  }
  for (std::size_t i = 0; i < route.hops.size(); ++i) {
    for (int p : route.hops[i].portals) {
      for (std::uint32_t c : portal_margin_cells_[static_cast<std::size_t>(p)]) {
        if (margin_generation_of_[c] == margin_generation_)
          continue;  // the earlier hop's margin keeps the cell
        margin_generation_of_[c] = margin_generation_;
        margin_stage_[c] = static_cast<std::uint16_t>(i + 1);
      }
    }
  }

  // Stage i heads for the cell of hop i's crossing; the last stage for the goal's cell. Whole
  // cells keep the estimate an exact integer: rounding a fractional one would put noise of a
  // unit on f across the octile plateau, and A* would then expand all of the plateau instead of
  // walking its deepest edge.
  const maps::GridMap& g = map_->grid();
  const auto to_cells = [&](const TPoint2D& p, int& x, int& y) {
    x = std::clamp(g.cell_x(p.x), 0, g.width() - 1);
    y = std::clamp(g.cell_y(p.y), 0, g.height() - 1);
  };
  const std::size_t stages = route.regions.size();
  stage_x_.assign(stages, 0);
  stage_y_.assign(stages, 0);
  stage_rest_.assign(stages, 0);
  to_cells(goal, stage_x_[stages - 1], stage_y_[stages - 1]);
  for (std::size_t i = stages - 1; i-- > 0;) {
    to_cells(route.hops[i].crossing, stage_x_[i], stage_y_[i]);
    stage_rest_[i] =
        stage_rest_[i + 1] + octile(stage_x_[i + 1] - stage_x_[i], stage_y_[i + 1] - stage_y_[i]);
  }
}

int HierarchicalPlanner::stuck_hop(const RegionRoute& route) const {
  if (route.hops.empty())
    return -1;
  std::vector<std::uint8_t> touched(map_->topology().regions().size(), 0);
  for (std::uint32_t c : astar_.expanded()) {
    const int r = map_->region_of_cell(c);
    if (r >= 0)
      touched[static_cast<std::size_t>(r)] = 1;
  }
  int furthest = 0;
  for (std::size_t i = 0; i < route.regions.size(); ++i) {
    if (touched[static_cast<std::size_t>(route.regions[i])])
      furthest = static_cast<int>(i);
  }
  // Stuck before the goal's region: the hop out of the furthest region reached is closed. In the
  // goal's region but not at the goal: its part is cut off from that side, so enter elsewhere.
  const int last = static_cast<int>(route.regions.size()) - 1;
  return furthest < last ? furthest : last - 1;
}

void HierarchicalPlanner::search(const PlanRequest& request, const Endpoints& ends, Path& path) {
  const ObstacleOverlay* overlay = request.overlay.get();
  const PlanningMap& map = *map_;
  const std::uint32_t start = ends.start, goal = ends.goal;
  const int start_region = map.region_of_cell(start), goal_region = map.region_of_cell(goal);

  auto td = Clock::now();
  std::vector<std::uint8_t> open(map.portals().size(), 0);
  for (std::size_t p = 0; p < open.size(); ++p)
    open[p] = map.portal_open(static_cast<int>(p), overlay) ? 1 : 0;
  path.time.dijkstra += elapsed_ms(td);

  CellPath cells;
  std::int64_t expanded = 0;
  for (int attempt = 0; attempt <= options_.max_reroutes; ++attempt) {
    td = Clock::now();
    const RegionRoute route =
        router_.route(request.start, start_region, request.goal, goal_region, open);
    path.time.dijkstra += elapsed_ms(td);
    if (!route.found)
      break;
    const auto tr = Clock::now();
    mark_route(route, request.goal);
    path.time.reduced_grid += elapsed_ms(tr);
    const auto ta = Clock::now();
    const std::uint32_t gen = margin_generation_;
    // The route stage of a cell, or -1 outside the reduced grid.
    const auto stage = [&](std::uint32_t c) {
      const int r = map.region_of_cell(c);
      const int s = r >= 0 ? region_stage_[static_cast<std::size_t>(r)] : -1;
      if (s >= 0)
        return s;
      return margin_generation_of_[c] == gen ? static_cast<int>(margin_stage_[c]) : -1;
    };
    const int w = map.grid().width();
    const double weight = options_.route_heuristic_weight;
    cells = astar_.search(
        start, goal, [&](std::uint32_t c) { return map.passable(c, overlay) && stage(c) >= 0; },
        [&](std::uint32_t c) {
          const auto s = static_cast<std::size_t>(stage(c));
          const int dx = static_cast<int>(c % static_cast<std::uint32_t>(w)) - stage_x_[s];
          const int dy = static_cast<int>(c / static_cast<std::uint32_t>(w)) - stage_y_[s];
          return static_cast<std::int64_t>(static_cast<double>(octile(dx, dy) + stage_rest_[s]) *
                                           weight);
        });
    path.time.astar += elapsed_ms(ta);
    expanded += static_cast<std::int64_t>(cells.expanded);
    if (cells.found) {
      path.region_route = route.regions;
      break;
    }
    const int hop = stuck_hop(route);
    if (hop < 0)
      break;
    for (int p : route.hops[static_cast<std::size_t>(hop)].portals)
      open[static_cast<std::size_t>(p)] = 0;
    ++path.reroutes;
  }
  if (!cells.found) {
    // The last resort, so that no path is missed that the whole grid has.
    const auto ta = Clock::now();
    cells = astar_.search(start, goal, [&](std::uint32_t c) { return map.passable(c, overlay); });
    path.time.astar += elapsed_ms(ta);
    expanded += static_cast<std::int64_t>(cells.expanded);
    path.whole_grid_fallback = true;
    path.region_route = regions_along(map, cells.cells);
  }
  path.expanded_cells = expanded;
  if (cells.found)
    adopt_cells(request, std::move(cells.cells), path);
}

std::vector<std::uint32_t> HierarchicalPlanner::last_reduced_cells() const {
  std::vector<std::uint32_t> out;
  const std::size_t n = map_->grid().cell_count();
  for (std::size_t c = 0; c < n; ++c) {
    if (!map_->grid().cspace_free_cells()[c])
      continue;
    const int r = map_->region_of_cell(c);
    if ((r >= 0 && region_stage_[static_cast<std::size_t>(r)] >= 0) ||
        margin_generation_of_[c] == margin_generation_)
      out.push_back(static_cast<std::uint32_t>(c));
  }
  return out;
}

}  // namespace hycar::deliberative
