#include "hycar/deliberative/hierarchical_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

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
      router_(*map_, options.route_cost,
              options.portal_point_spacing_radii * map_->grid().robot_radius()),
      distances_(*map_, router_),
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

  // Stage i heads for hop i's crossing cell, the last stage for the goal's cell. The estimate in
  // stage i is the precomputed grid distance to that crossing (octile where its field does not
  // reach), plus the route's grid length from there on. Whole cells and integer distances keep
  // it an exact integer: rounding a fractional one would put noise of a
  // unit on f across the octile plateau, and A* would then expand all of the plateau instead
  // of walking its deepest edge.
  const maps::GridMap& g = map_->grid();
  const auto to_cells = [&](const TPoint2D& p, int& x, int& y) {
    x = std::clamp(g.cell_x(p.x), 0, g.width() - 1);
    y = std::clamp(g.cell_y(p.y), 0, g.height() - 1);
  };
  const std::size_t stages = route.regions.size();
  stage_x_.assign(stages, 0);
  stage_y_.assign(stages, 0);
  stage_rest_.assign(stages, 0);
  stage_point_.assign(stages, -1);
  to_cells(goal, stage_x_[stages - 1], stage_y_[stages - 1]);
  for (std::size_t i = 0; i + 1 < stages; ++i) {
    if (route.hops[i].point >= 0)
      distances_.ensure(route.hops[i].point);
  }
  for (std::size_t i = stages - 1; i-- > 0;) {
    stage_point_[i] = route.hops[i].point;
    to_cells(route.hops[i].crossing, stage_x_[i], stage_y_[i]);
    // The leg from this crossing to the next one (or to the goal) through region i + 1, as the
    // grid distance the crossings' fields give; octile where they do not reach.
    std::int64_t leg = octile(stage_x_[i + 1] - stage_x_[i], stage_y_[i + 1] - stage_y_[i]);
    std::uint32_t d = CrossingDistances::kUnreached;
    if (stage_point_[i] >= 0 && stage_point_[i + 1] >= 0)
      d = distances_.between(stage_point_[i], stage_point_[i + 1]);
    else if (stage_point_[i] >= 0)
      d = distances_.distance(
          stage_point_[i], static_cast<std::uint32_t>(g.index(stage_x_[i + 1], stage_y_[i + 1])));
    if (d != CrossingDistances::kUnreached)
      leg = d;
    stage_rest_[i] = stage_rest_[i + 1] + leg;
  }
}

CellPath HierarchicalPlanner::restricted_search(const RegionRoute& route,
                                                const ObstacleOverlay* overlay, std::uint32_t start,
                                                std::uint32_t goal) {
  // Raw views of the tables, copied into the lambdas: through references the compiler must
  // assume that the search's own stores (costs, stamps) may change them, and reloads every
  // table at every cell.
  const std::int32_t* const region_of = map_->topology().cell_regions().data();
  const int* const region_stage = region_stage_.data();
  const std::uint32_t* const margin_generation_of = margin_generation_of_.data();
  const std::uint16_t* const margin_stage = margin_stage_.data();
  const std::uint32_t generation = margin_generation_;
  const std::uint8_t* const cspace = map_->grid().cspace_free_cells().data();
  const std::uint32_t* const rank = distances_.rank();
  const int* const stage_region = route.regions.data();
  const int* const stage_point = stage_point_.data();
  const int* const stage_x = stage_x_.data();
  const int* const stage_y = stage_y_.data();
  const std::int64_t* const stage_rest = stage_rest_.data();
  // Each stage's own field over its own region, looked up once for the whole search.
  own_field_.assign(route.regions.size(), nullptr);
  for (std::size_t i = 0; i < own_field_.size(); ++i) {
    if (stage_point_[i] >= 0)
      own_field_[i] = distances_.field(stage_point_[i], route.regions[i]);
  }
  const std::uint32_t* const* const own_field = own_field_.data();
  const CrossingDistances* const distances = &distances_;
  const auto w = static_cast<std::uint32_t>(map_->grid().width());
  // The weight in 1/1024ths: an integer product keeps the estimate off the floating-point unit.
  const std::int64_t weight = std::llround(options_.route_heuristic_weight * 1024);

  // The route stage of a cell, or -1 outside the reduced grid. The search asks for the
  // heuristic of a cell right after asking whether it may enter it, so the last answer is kept.
  struct Memo {
    std::uint32_t cell = std::numeric_limits<std::uint32_t>::max();
    int stage = -1, region = -1;
  } memo;
  const auto stage = [=, &memo](std::uint32_t c) {
    if (c == memo.cell)
      return memo.stage;
    const int r = region_of[c];
    int s = r >= 0 ? region_stage[r] : -1;
    if (s < 0 && margin_generation_of[c] == generation)
      s = margin_stage[c];
    memo = {c, s, r};
    return s;
  };
  const auto passable = [=](std::uint32_t c) {
    return cspace[c] && !(overlay && overlay->blocks(c)) && stage(c) >= 0;
  };
  const auto heuristic = [=, &memo](std::uint32_t c) {
    const int s = stage(c);
    std::int64_t to_crossing = CrossingDistances::kUnreached;
    if (own_field[s] && memo.region == stage_region[s])
      to_crossing = own_field[s][rank[c]];
    else if (stage_point[s] >= 0)
      to_crossing = distances->distance(stage_point[s], c);
    if (to_crossing == CrossingDistances::kUnreached)
      to_crossing =
          octile(static_cast<int>(c % w) - stage_x[s], static_cast<int>(c / w) - stage_y[s]);
    return (to_crossing + stage_rest[s]) * weight / 1024;
  };
  return astar_.search(start, goal, passable, heuristic);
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
    cells = restricted_search(route, overlay, start, goal);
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
