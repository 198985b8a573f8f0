#include <cstddef>

#include "hycar/maps/grid_map.h"
#include "hycar/maps/topo_map.h"
#include "topo_builder.h"

namespace hycar::maps {

TopoMap TopoMap::build(const PolygonMap& map, const GridMap& grid, const TopoOptions& options) {
  TopoMap t;
  topo_build::Builder(map, grid, options).run(t.regions_, t.edges_, t.cell_region_);
  return t;
}

std::size_t TopoMap::portal_count() const {
  std::size_t n = 0;
  for (const auto& e : edges_)
    n += e.portals.size();
  return n;
}

int TopoMap::region_at(const mrpt::math::TPoint2D& p, const GridMap& grid) const {
  const int cx = grid.cell_x(p.x), cy = grid.cell_y(p.y);
  if (!grid.inside(cx, cy))
    return -1;
  return cell_region_[grid.index(cx, cy)];
}

}  // namespace hycar::maps
