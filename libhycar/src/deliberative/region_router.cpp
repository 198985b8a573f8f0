#include "hycar/deliberative/region_router.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

using mrpt::math::TPoint2D;

namespace {

constexpr int kMaxPointsPerPortal = 9;
constexpr double kInf = std::numeric_limits<double>::infinity();

double distance(const TPoint2D& a, const TPoint2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// (cost, node), smallest cost first, ties to the lower node: a deterministic order.
using QueueEntry = std::pair<double, int>;
using MinQueue = std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<>>;

}  // namespace

RegionRouter::RegionRouter(const PlanningMap& map, RouteCost cost, double point_spacing)
    : map_(map), cost_(cost) {
  // One and a half radii from either jamb: the crossing cell is then well inside the
  // configuration space, never on its rounded edge where it may not be passable.
  const double inset = 1.5 * map.grid().robot_radius();
  for (const PortalRef& p : map.portals()) {
    auto& ids = portal_points_.emplace_back();
    const TPoint2D a = p.segment.point1, b = p.segment.point2;
    const double len = distance(a, b);
    // The robot's centre crosses at least a radius from either jamb.
    const double usable = std::max(0.0, len - 2 * inset);
    const int n = usable <= point_spacing
                      ? 1
                      : std::min(kMaxPointsPerPortal,
                                 static_cast<int>(std::floor(usable / point_spacing)) + 1);
    for (int i = 0; i < n; ++i) {
      const double s = n == 1 ? 0.5 : (inset + usable * i / (n - 1)) / len;
      ids.push_back(static_cast<int>(points_.size()));
      points_.push_back({a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)});
      point_portal_.push_back(static_cast<int>(portal_points_.size()) - 1);
    }
  }
}

RegionRoute RegionRouter::route(const TPoint2D& start, int start_region, const TPoint2D& goal,
                                int goal_region, const std::vector<std::uint8_t>& open) const {
  if (start_region == goal_region) {
    RegionRoute r;
    r.found = true;
    r.regions = {start_region};
    r.cost = distance(start, goal);
    return r;
  }
  return cost_ == RouteCost::Centroids ? by_centroids(start_region, goal_region, open)
                                       : by_portals(start, start_region, goal, goal_region, open);
}

RegionRoute RegionRouter::by_centroids(int start_region, int goal_region,
                                       const std::vector<std::uint8_t>& open) const {
  const auto& topo = map_.topology();
  const auto& edges = topo.edges();
  const std::size_t n = topo.regions().size();
  std::vector<double> dist(n, kInf);
  std::vector<int> via_edge(n, -1);
  MinQueue queue;
  dist[static_cast<std::size_t>(start_region)] = 0;
  queue.push({0.0, start_region});
  // Open portals per edge, gathered once for this call.
  std::vector<std::vector<int>> edge_open(edges.size());
  for (std::size_t p = 0; p < map_.portals().size(); ++p) {
    if (open[p])
      edge_open[static_cast<std::size_t>(map_.portals()[p].edge)].push_back(static_cast<int>(p));
  }
  while (!queue.empty()) {
    const auto [d, r] = queue.top();
    queue.pop();
    if (d > dist[static_cast<std::size_t>(r)])
      continue;
    if (r == goal_region)
      break;
    for (int p : map_.region_portals(r)) {
      const PortalRef& portal = map_.portals()[static_cast<std::size_t>(p)];
      const auto e = static_cast<std::size_t>(portal.edge);
      // Each edge is relaxed once, from its first portal in the list.
      if (edge_open[e].empty() || edge_open[e].front() != p)
        continue;
      const int other = portal.region_a == r ? portal.region_b : portal.region_a;
      const double nd = d + edges[e].weight;
      if (nd < dist[static_cast<std::size_t>(other)]) {
        dist[static_cast<std::size_t>(other)] = nd;
        via_edge[static_cast<std::size_t>(other)] = static_cast<int>(e);
        queue.push({nd, other});
      }
    }
  }
  RegionRoute out;
  if (!std::isfinite(dist[static_cast<std::size_t>(goal_region)]))
    return out;
  out.found = true;
  out.cost = dist[static_cast<std::size_t>(goal_region)];
  for (int r = goal_region; r != start_region;) {
    const auto e = static_cast<std::size_t>(via_edge[static_cast<std::size_t>(r)]);
    const int prev = edges[e].from == r ? edges[e].to : edges[e].from;
    const auto& seg = map_.portals()[static_cast<std::size_t>(edge_open[e].front())].segment;
    out.hops.push_back({prev,
                        r,
                        edge_open[e],
                        {(seg.point1.x + seg.point2.x) / 2, (seg.point1.y + seg.point2.y) / 2}});
    out.regions.push_back(r);
    r = prev;
  }
  out.regions.push_back(start_region);
  std::reverse(out.regions.begin(), out.regions.end());
  std::reverse(out.hops.begin(), out.hops.end());
  return out;
}

RegionRoute RegionRouter::by_portals(const TPoint2D& start, int start_region, const TPoint2D& goal,
                                     int goal_region, const std::vector<std::uint8_t>& open) const {
  // Node 2k + s is crossing point k entered into side s (0: region_a, 1: region_b); the start
  // is node S, the goal node G. A* with the straight line to the goal, which every leg's cost
  // (a straight line itself) bounds, so the first time a node is settled it is settled right.
  const int points = static_cast<int>(points_.size());
  const int S = 2 * points, G = S + 1;
  std::vector<double> dist(static_cast<std::size_t>(G) + 1, kInf);
  std::vector<int> prev(dist.size(), -1);
  std::vector<std::uint8_t> settled(dist.size(), 0);
  const auto region_of_node = [&](int node) {
    if (node == S)
      return start_region;
    const PortalRef& p = map_.portals()[static_cast<std::size_t>(point_portal_[node / 2])];
    return node % 2 == 0 ? p.region_a : p.region_b;
  };
  const auto position = [&](int node) {
    return node == S ? start : node == G ? goal : points_[static_cast<std::size_t>(node / 2)];
  };
  const auto relax = [&](MinQueue& queue, int from, int to, double d) {
    if (d < dist[static_cast<std::size_t>(to)]) {
      dist[static_cast<std::size_t>(to)] = d;
      prev[static_cast<std::size_t>(to)] = from;
      queue.push({d + distance(position(to), goal), to});
    }
  };

  MinQueue queue;
  dist[static_cast<std::size_t>(S)] = 0;
  queue.push({distance(start, goal), S});
  while (!queue.empty()) {
    const int u = queue.top().second;
    queue.pop();
    if (settled[static_cast<std::size_t>(u)])
      continue;
    settled[static_cast<std::size_t>(u)] = 1;
    if (u == G)
      break;
    const double d = dist[static_cast<std::size_t>(u)];
    const int region = region_of_node(u);
    const TPoint2D here = position(u);
    const int came_through = u == S ? -1 : point_portal_[u / 2];
    if (region == goal_region)
      relax(queue, u, G, d + distance(here, goal));
    for (int p : map_.region_portals(region)) {
      if (!open[static_cast<std::size_t>(p)] || p == came_through)
        continue;
      const PortalRef& portal = map_.portals()[static_cast<std::size_t>(p)];
      const int side = portal.region_a == region ? 1 : 0;  // entering the other region
      for (int k : portal_points_[static_cast<std::size_t>(p)]) {
        const int v = 2 * k + side;
        if (!settled[static_cast<std::size_t>(v)])
          relax(queue, u, v, d + distance(here, points_[static_cast<std::size_t>(k)]));
      }
    }
  }
  RegionRoute out;
  if (!std::isfinite(dist[static_cast<std::size_t>(G)]))
    return out;
  out.found = true;
  out.cost = dist[static_cast<std::size_t>(G)];
  std::vector<int> nodes;
  for (int v = prev[static_cast<std::size_t>(G)]; v != S; v = prev[static_cast<std::size_t>(v)])
    nodes.push_back(v);
  std::reverse(nodes.begin(), nodes.end());
  out.regions.push_back(start_region);
  for (int v : nodes) {
    const int to = region_of_node(v);
    out.hops.push_back({out.regions.back(),
                        to,
                        {point_portal_[v / 2]},
                        points_[static_cast<std::size_t>(v / 2)],
                        v / 2});
    out.regions.push_back(to);
  }
  return out;
}

}  // namespace hycar::deliberative
