#pragma once

#include <mrpt/math/TPoint2D.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace hycar::vital {

// The histogram grid of Borenstein & Koren's VFF: square cells holding the certainty that
// something is there, raised by the echoes that land in them and lowered by the readings that
// pass through them (the HIMM update: one cell per reading, on its cone's axis). It lives in
// whatever frame the caller gives its points in, and it keeps only the `cells` x `cells` around
// its centre: storage is a torus that scrolls with the centre, a cell sharing its slot with one
// that has fallen behind taking the slot over, so that the memory is fixed however far the robot
// drives and nothing needs copying as it moves.
class CertaintyGrid {
 public:
  // Increment 3 and cap 15 are Borenstein & Koren's (HIMM): five echoes make a cell certain.
  // Their decrement is 1; here a pass lowers by as much as an echo raises, because a 30 degree
  // cone reads the nearest thing anywhere across it and plotting that on the axis puts phantom
  // cells where the axis is free (ahead in a corridor, the walls; in a doorway, the jambs).
  // At 1 such a cell takes 15 cycles to clear, and the lingering phantoms doubled the weave in
  // corridors; the cost is that an obstacle echoing in only one cycle out of two never builds
  // up.
  struct Options {
    double cell_size = 0.02;  // m: the paper's robot (6 x 8 cm) covers 3 x 4 cells
    int cells = 64;           // per side of the window kept: 62 cm either side, 49 kB (the avoid
                              // obstacles behaviour asks for more when its window is larger)
    int increment = 3;        // per echo
    int decrement = 3;        // per reading passing through
    int max_certainty = 15;
  };

  explicit CertaintyGrid(const Options& options);

  // Moves the kept window so that `centre` lies in its middle cell. Cells beyond reach of the
  // new centre are no longer written or read.
  void centre_on(const mrpt::math::TPoint2D& centre);
  // A reading seen empty from `from` along `angle` for `length`: every cell it crosses short of
  // the one it ends in loses certainty.
  void clear_ray(const mrpt::math::TPoint2D& from, double angle, double length);
  // An echo at `at`: its cell gains certainty, up to the cap.
  void add_echo(const mrpt::math::TPoint2D& at);
  // Every cell lowered by one: what nothing has confirmed fades (odometry drifts).
  void age();

  // Calls f(centre of the cell, certainty in (0, 1]) for every cell with certainty whose centre
  // lies within `radius` of `around`, in a fixed order.
  template <class F>
  void for_each_within(const mrpt::math::TPoint2D& around, double radius, F f) const;

 private:
  struct Cell {
    int ix = 0, iy = 0;  // which cell of the plane holds the slot
    int certainty = 0;
  };

  int index_of(double coordinate) const;
  bool in_reach(int ix, int iy) const;
  std::size_t slot_of(int ix, int iy) const;
  const Cell* find(int ix, int iy) const;

  Options options_;
  std::vector<Cell> slots_;
  int centre_ix_ = 0, centre_iy_ = 0;
};

template <class F>
void CertaintyGrid::for_each_within(const mrpt::math::TPoint2D& around, double radius, F f) const {
  const int reach = static_cast<int>(std::ceil(radius / options_.cell_size));
  const int cx = index_of(around.x), cy = index_of(around.y);
  for (int ix = cx - reach; ix <= cx + reach; ++ix) {
    for (int iy = cy - reach; iy <= cy + reach; ++iy) {
      const Cell* cell = find(ix, iy);
      if (cell == nullptr || cell->certainty <= 0)
        continue;
      const mrpt::math::TPoint2D c{(ix + 0.5) * options_.cell_size,
                                   (iy + 0.5) * options_.cell_size};
      if (std::hypot(c.x - around.x, c.y - around.y) <= radius)
        f(c, static_cast<double>(cell->certainty) / options_.max_certainty);
    }
  }
}

}  // namespace hycar::vital
