#pragma once

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <vector>

#include <mrpt/math/TPoint2D.h>

#include "hycar/localizer/range_oracle.h"

namespace hycar::maps {
class GridMap;
}

namespace hycar::localizer {

// What a range sensor with a conical field of view should read from every free cell of a grid,
// precomputed so that the particle filter's hot loop is a table look-up instead of ray marching.
//
// Value: the distance from the cell centre to the nearest occupied cell inside the cone (axis =
// heading, full width = aperture; aperture 0 is a single beam), capped at max_range. Headings
// are `headings` evenly spaced directions, heading k at k * 2*pi / headings from +x,
// counter-clockwise. Ranges are stored as uint16 in units of max_range / 65535, so the
// quantisation error is at most max_range / 131070 (8 micrometres at 1 m).
//
// Accuracy against the grid's own cells: exact along each sampled ray (grid traversal finds the
// very cell boundary a ray enters), with rays at most resolution / max_range rad apart plus the
// two exact cone edges, so nothing wider than one cell at max_range falls between rays. Against
// the continuous map the rasterisation (cell-centre rule) adds up to about a cell.
//
// When the full table does not fit in max_bytes it is built at a coarser stride: only every
// stride-th cell in x and y is sampled and a query answers from the nearest free sample, which
// moves the sensor by up to stride / 2 cells along each axis.
//
// Tiles: the samples are kept in square tiles of kTile x kTile, each filled when first asked
// for (`on_demand`), or all at once (`build`, a cache file). A robot that knows where it starts
// asks only for the tiles around it, a few of a large floor's thousands: its first cycle does
// not wait for the whole building, and memory follows the ground it covers. A global draw asks
// `prepare` for every tile its particles stand in, which fills them on all cores. A tile's
// values do not depend on when, or by which thread, it was filled: the same queries give the
// same answers as a table built whole.
class ExpectedRangeTable final : public RangeOracle {
 public:
  // A table whose tiles are filled on first use. Throws InputError for out-of-range
  // parameters and when no stride up to kMaxStride fits the whole table in max_bytes.
  //
  // With a cache directory (TableCache), the whole table is kept there: fill_all reads it from
  // there when it can, and a table whose last tile was filled here is written there. Lookups
  // never read the cache: the tiles round a known pose take less time to fill than the whole
  // table takes to read, and far less memory.
  static std::unique_ptr<ExpectedRangeTable> on_demand(const maps::GridMap& grid, double aperture,
                                                       double max_range, int headings,
                                                       std::size_t max_bytes,
                                                       const std::filesystem::path& cache_dir = {});
  // The whole table, every tile filled on all cores.
  static std::unique_ptr<ExpectedRangeTable> build(const maps::GridMap& grid, double aperture,
                                                   double max_range, int headings,
                                                   std::size_t max_bytes);

  // The same table, shared: the runs of a batch use the same map and sensors again and again.
  // The last few tables made in the process are kept, keyed by the grid's contents and the
  // parameters. Thread-safe, tiles included.
  static std::shared_ptr<const ExpectedRangeTable> shared(
      const maps::GridMap& grid, double aperture, double max_range, int headings,
      std::size_t max_bytes, const std::filesystem::path& cache_dir = {});

  ~ExpectedRangeTable() override;
  ExpectedRangeTable(const ExpectedRangeTable&) = delete;
  ExpectedRangeTable& operator=(const ExpectedRangeTable&) = delete;

  // The whole table as bytes, in this machine's byte order, for TableCache; fills what is
  // missing first.
  void write(std::ostream& out) const;
  // A table written by `write`, if it is one built from this grid with these parameters;
  // nullptr for a stream from another grid, other parameters, another byte order or format
  // version, or one cut short.
  static std::unique_ptr<ExpectedRangeTable> read(std::istream& in, const maps::GridMap& grid,
                                                  double aperture, double max_range, int headings,
                                                  std::size_t max_bytes);

  // Fills, on all cores, every missing tile a sensor within `reach` of one of the points may
  // read from. Lookups fill a missing tile themselves; this only spreads a large draw's many
  // tiles over the cores.
  void prepare(const std::vector<mrpt::math::TPoint2D>& points, double reach) const;
  // Fills every missing tile: from the cache when it holds this table, else on all cores.
  void fill_all() const override;
  // Every tile filled: nothing left to prepare.
  bool complete() const { return filled_.load(std::memory_order_acquire) == needed_; }

  // The stored reading for the nearest stored heading (no interpolation: the cone minimum is not
  // linear in the heading, and interpolating would blur edges the filter wants sharp). 0 for a
  // point in an occupied cell, outside the grid, or non-finite input.
  double expected(double x, double y, double heading) const override {
    return lookup(x, y, heading);
  }
  // The same, inline for the particle filter's loop, which calls it without a virtual call.
  double lookup(double x, double y, double heading) const {
    const double fx = (x - x_min_) * inv_resolution_;
    const double fy = (y - y_min_) * inv_resolution_;
    // Also false for NaN.
    if (!(fx >= 0 && fy >= 0 && fx < width_ && fy < height_) || !std::isfinite(heading))
      return 0;
    // Through int, which is one instruction: double to size_t is a branchy sequence on x86-64.
    const int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
    if (!cell_free(cx, cy))
      return 0;
    if (stride_ != 1)
      return lookup_strided(cx, cy, heading);
    return range_at(sample_row(cx, cy), heading);
  }

  int stride() const { return stride_; }
  int headings() const { return headings_; }
  double max_range() const { return max_range_; }
  double aperture() const { return aperture_; }
  // The memory cap the table was built under, which chose its stride.
  std::size_t max_bytes_cap() const { return max_bytes_; }
  // Memory the table keeps: the tiles filled so far, the tile index and the occupancy bits;
  // not the distance field an on-demand table fills its tiles from.
  std::size_t bytes() const override;

  static constexpr int kMaxStride = 16;
  // Samples along a tile's side: 0.8 m at 5 cm, 72 headings make 36 KiB a tile.
  static constexpr int kTile = 16;

 private:
  struct Filler;  // what fills a tile: the distance field and the ray fan

  ExpectedRangeTable() = default;

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0;
  double inv_resolution_ = 0;
  double unit_ = 0;  // metres per stored range unit
  double x_min_ = 0;
  double y_min_ = 0;
  double aperture_ = 0;
  double max_range_ = 0;
  int headings_ = 0;
  std::size_t max_bytes_ = 0;  // the cap it was built under, which chose the stride
  int stride_ = 1;
  int samples_x_ = 0;
  int samples_y_ = 0;
  int tiles_x_ = 0;
  int tiles_y_ = 0;
  // One bit per grid cell, so that occupied cells read 0 even between samples.
  std::vector<std::uint64_t> free_bits_;
  // Per tile: its kTile * kTile samples' rows of `headings` ranges, row-major, once filled;
  // nullptr before, and for ever for a tile without a free sample. Published with release
  // order, so a reader that sees the pointer sees the ranges. The table owns them.
  std::unique_ptr<std::atomic<std::uint16_t*>[]> tiles_;
  std::vector<std::uint8_t> tile_has_free_;  // per tile: 1 when it holds a free sample
  std::size_t needed_ = 0;                   // tiles with a free sample
  mutable std::atomic<std::size_t> filled_{0};
  // Set while tiles are missing, and let go once all are in. Shared with the threads filling a
  // tile at that moment.
  mutable std::shared_ptr<const Filler> filler_;
  mutable std::mutex fill_mutex_;
  std::filesystem::path cache_dir_;  // where the whole table is kept, if anywhere
  std::filesystem::path cache_file_;

  const std::uint16_t* sample_row(int sx, int sy) const {
    const std::size_t t = static_cast<std::size_t>(sy / kTile) * tiles_x_ + sx / kTile;
    const std::uint16_t* tile = tiles_[t].load(std::memory_order_acquire);
    if (!tile)
      tile = fill_tile(t);
    return tile + (static_cast<std::size_t>(sy % kTile) * kTile + sx % kTile) *
                      static_cast<std::size_t>(headings_);
  }

  // The stored range of a sample's row for the nearest stored heading. Headings from particles
  // stay within a few turns of 0; far outside, std::remainder brings them back first.
  double range_at(const std::uint16_t* row, double heading) const {
    constexpr double kInvTwoPi = 0.15915494309189535;
    double turns = heading * kInvTwoPi;
    if (!(std::abs(turns) < 1e6))
      turns = std::remainder(heading * kInvTwoPi, 1.0);
    const double u = turns * headings_ + 0.5;
    long k = static_cast<long>(u);
    k -= u < static_cast<double>(k) ? 1 : 0;  // floor, for negative u too
    // Particles' headings are wrapped, so k is nearly always within one turn: the division
    // is left for the rest.
    if (k < 0 || k >= headings_) {
      k %= headings_;
      k += k < 0 ? headings_ : 0;
    }
    return row[k] * unit_;
  }
  bool cell_free(int cx, int cy) const {
    const std::size_t i = static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) +
                          static_cast<std::size_t>(cx);
    return (free_bits_[i / 64] >> (i % 64)) & 1;
  }
  bool sample_free(int sx, int sy) const { return cell_free(sx * stride_, sy * stride_); }
  double lookup_strided(int cx, int cy, double heading) const;
  // Fills tile t if it is still missing, and returns it.
  const std::uint16_t* fill_tile(std::size_t t) const;
  // Puts a tile filled here in place unless another thread was first, and keeps the table in
  // the cache if that was its last; returns the tile in place.
  std::uint16_t* publish(std::size_t t, std::unique_ptr<std::uint16_t[]> tile) const;
  // The same, without the cache; true when it was the last tile.
  bool publish_loaded(std::size_t t, std::unique_ptr<std::uint16_t[]> tile) const;
  void fill_tiles(const std::vector<std::size_t>& missing) const;
  std::shared_ptr<const Filler> filler() const;
  std::unique_ptr<std::uint16_t[]> make_tile(const Filler& filler, std::size_t t) const;
  // Puts in the missing tiles of a stream `write` made from this very table (same layout,
  // occupancy and parameters, range data intact); false, and nothing changed, otherwise.
  bool load_tiles(std::istream& in) const;
};

}  // namespace hycar::localizer
