#include "hycar/deliberative/planning_map.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hycar::deliberative {
namespace {

// Distance from each cell centre to the nearest wall, in metres: OpenCV's exact Euclidean
// transform measures to the nearest occupied centre, and the wall face lies half a cell before
// it.
std::vector<float> wall_distances(const maps::GridMap& grid) {
  cv::Mat free(grid.height(), grid.width(), CV_8U,
               const_cast<std::uint8_t*>(grid.free_cells().data()));
  cv::Mat padded, distance;
  cv::copyMakeBorder(free, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  std::vector<float> out(grid.cell_count(), 0.0f);
  const float res = static_cast<float>(grid.resolution());
  for (int cy = 0; cy < grid.height(); ++cy) {
    const float* d = distance.ptr<float>(cy + 1) + 1;
    float* o = out.data() + grid.index(0, cy);
    for (int cx = 0; cx < grid.width(); ++cx)
      o[cx] = d[cx] > 0 ? (d[cx] - 0.5f) * res : 0.0f;
  }
  return out;
}

// The cells a segment passes through, sampled at a quarter cell so that none is skipped.
std::vector<std::uint32_t> cells_along(const maps::GridMap& grid, const mrpt::math::TSegment2D& s) {
  const double len = std::hypot(s.point2.x - s.point1.x, s.point2.y - s.point1.y);
  const int n = std::max(1, static_cast<int>(std::ceil(4 * len / grid.resolution())));
  std::vector<std::uint32_t> cells;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const int cx = grid.cell_x(s.point1.x + t * (s.point2.x - s.point1.x));
    const int cy = grid.cell_y(s.point1.y + t * (s.point2.y - s.point1.y));
    if (!grid.inside(cx, cy))
      continue;
    const auto c = static_cast<std::uint32_t>(grid.index(cx, cy));
    if (cells.empty() || cells.back() != c)
      cells.push_back(c);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

}  // namespace

PlanningMap::PlanningMap(std::shared_ptr<const maps::Environment> env) : env_(std::move(env)) {
  if (!env_ || !env_->topology)
    throw std::invalid_argument("PlanningMap needs an environment with its topology");
  const maps::GridMap& g = env_->grid;
  cspace_ = g.cspace_free_cells().data();
  wall_distance_ = wall_distances(g);

  const auto& topo = *env_->topology;
  region_cells_.resize(topo.regions().size());
  region_portals_.resize(topo.regions().size());
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    const int r = topo.region_of_cell(c);
    if (r >= 0)
      region_cells_[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(c));
  }
  for (std::size_t e = 0; e < topo.edges().size(); ++e) {
    const auto& edge = topo.edges()[e];
    for (std::size_t k = 0; k < edge.portals.size(); ++k) {
      PortalRef p;
      p.edge = static_cast<int>(e);
      p.index = static_cast<int>(k);
      p.region_a = edge.from;
      p.region_b = edge.to;
      p.segment = edge.portals[k].segment;
      p.traversable = edge.portals[k].traversable;
      p.cells = cells_along(g, p.segment);
      const int id = static_cast<int>(portals_.size());
      region_portals_[static_cast<std::size_t>(edge.from)].push_back(id);
      region_portals_[static_cast<std::size_t>(edge.to)].push_back(id);
      portals_.push_back(std::move(p));
    }
  }
}

bool PlanningMap::portal_open(int portal, const ObstacleOverlay* overlay) const {
  const PortalRef& p = portals_[static_cast<std::size_t>(portal)];
  if (!p.traversable)
    return false;
  return std::any_of(p.cells.begin(), p.cells.end(),
                     [&](std::uint32_t c) { return passable(c, overlay); });
}

std::int64_t PlanningMap::cell_at(const mrpt::math::TPoint2D& p) const {
  const maps::GridMap& g = grid();
  const int cx = g.cell_x(p.x), cy = g.cell_y(p.y);
  if (!g.inside(cx, cy))
    return -1;
  return static_cast<std::int64_t>(g.index(cx, cy));
}

mrpt::math::TPoint2D PlanningMap::cell_centre(std::uint32_t cell) const {
  const maps::GridMap& g = grid();
  return g.cell_center(static_cast<int>(cell % static_cast<std::uint32_t>(g.width())),
                       static_cast<int>(cell / static_cast<std::uint32_t>(g.width())));
}

}  // namespace hycar::deliberative
