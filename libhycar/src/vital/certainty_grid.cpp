#include "hycar/vital/certainty_grid.h"

#include <algorithm>
#include <cstdlib>

namespace hycar::vital {

CertaintyGrid::CertaintyGrid(const Options& options)
    : options_(options),
      slots_(static_cast<std::size_t>(options.cells) * static_cast<std::size_t>(options.cells)) {}

int CertaintyGrid::index_of(double coordinate) const {
  return static_cast<int>(std::floor(coordinate / options_.cell_size));
}

void CertaintyGrid::centre_on(const mrpt::math::TPoint2D& centre) {
  centre_ix_ = index_of(centre.x);
  centre_iy_ = index_of(centre.y);
}

bool CertaintyGrid::in_reach(int ix, int iy) const {
  // Half the side less one, so that no two cells in reach share a slot.
  const int half = options_.cells / 2 - 1;
  return std::abs(ix - centre_ix_) <= half && std::abs(iy - centre_iy_) <= half;
}

std::size_t CertaintyGrid::slot_of(int ix, int iy) const {
  const int n = options_.cells;
  const int sx = ((ix % n) + n) % n, sy = ((iy % n) + n) % n;
  return static_cast<std::size_t>(sy) * static_cast<std::size_t>(n) + static_cast<std::size_t>(sx);
}

const CertaintyGrid::Cell* CertaintyGrid::find(int ix, int iy) const {
  if (!in_reach(ix, iy))
    return nullptr;
  const Cell& c = slots_[slot_of(ix, iy)];
  return c.ix == ix && c.iy == iy ? &c : nullptr;
}

void CertaintyGrid::clear_ray(const mrpt::math::TPoint2D& from, double angle, double length) {
  // Half-cell steps visit every cell the ray crosses but for corners it only grazes; each cell
  // is lowered once however many steps fall in it. The cell the ray ends in is left alone: that
  // is where an echo lands.
  const double step = options_.cell_size / 2;
  const double cx = std::cos(angle), cy = std::sin(angle);
  const int end_ix = index_of(from.x + length * cx), end_iy = index_of(from.y + length * cy);
  int last_ix = end_ix, last_iy = end_iy;
  for (double s = 0; s < length; s += step) {
    const int ix = index_of(from.x + s * cx), iy = index_of(from.y + s * cy);
    if (ix == end_ix && iy == end_iy)
      break;
    if (ix == last_ix && iy == last_iy)
      continue;
    last_ix = ix;
    last_iy = iy;
    if (!in_reach(ix, iy))
      break;  // the ray only leaves the window from here on
    Cell& c = slots_[slot_of(ix, iy)];
    if (c.ix == ix && c.iy == iy)
      c.certainty = std::max(0, c.certainty - options_.decrement);
  }
}

void CertaintyGrid::add_echo(const mrpt::math::TPoint2D& at) {
  const int ix = index_of(at.x), iy = index_of(at.y);
  if (!in_reach(ix, iy))
    return;
  Cell& c = slots_[slot_of(ix, iy)];
  if (c.ix != ix || c.iy != iy)
    c = {ix, iy, 0};  // the slot's previous cell has fallen out of reach
  c.certainty = std::min(options_.max_certainty, c.certainty + options_.increment);
}

void CertaintyGrid::age() {
  for (Cell& c : slots_)
    c.certainty = std::max(0, c.certainty - 1);
}

}  // namespace hycar::vital
