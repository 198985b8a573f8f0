#pragma once

#include <atomic>
#include <cmath>
#include <compare>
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
// Samples on demand: each sample's ranges are filled the first time a lookup needs them
// (`on_demand`), or all at once (`build`, a cache file), and kept in square tiles of kTile x
// kTile samples, each made when a sample of it is first filled. A robot that knows where it
// starts asks only for the samples around it, a few of a large floor's millions: its first cycle
// does not wait for the whole building, and memory follows the ground it covers. A global draw
// asks `prepare` for the samples its particles' sensors stand on, which fills them on all cores:
// on a 95 x 59 m floor its 10 000 particles' sensors read some 160 000 samples of 2.2 million.
// A sample's values do not depend on when, or by which thread, it was filled: the same queries
// give the same answers as a table built whole.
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

  // Fills, on all cores, the missing samples that lookups at these points (the positions of a
  // draw's sensors) will read. Lookups fill a missing sample themselves; this only spreads a
  // large draw's many samples over the cores.
  void prepare(const std::vector<mrpt::math::TPoint2D>& points) const;
  // Fills every missing sample: from the cache when it holds this table, else on all cores.
  void fill_all() const;
  // Every free sample filled: nothing left to prepare.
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
  // Memory the table keeps: the tiles made so far, the tile index and the occupancy bits; not
  // the distance field an on-demand table fills its samples from.
  std::size_t bytes() const override;

  static constexpr int kMaxStride = 16;
  // Samples along a tile's side: 0.1 m at 5 cm, 72 headings make 580 bytes a tile. Small, so
  // that the samples a global draw scatters over a floor bring few others along: on a 95 x 59 m
  // floor, tiles of 4 x 4 took the draw's first cycle to 405 MB, of 2 x 2 to 354 MB.
  static constexpr int kTile = 2;

 private:
  struct Filler;  // what fills a sample: the distance field and the ray fan
  // A tile: its kTile * kTile samples' rows of `headings` ranges, row-major, and each sample's
  // state. Made whole (every range at the cap), then filled sample by sample.
  struct Tile {
    std::unique_ptr<std::uint16_t[]> ranges;
    std::unique_ptr<std::atomic<std::uint8_t>[]> state;
  };
  // A sample's state: missing, being filled by one thread (others wait), or ready to read.
  static constexpr std::uint8_t kMissing = 0, kFilling = 1, kReady = 2;
  // A free sample to fill: its tile, its row in the tile, its sample coordinates.
  struct SampleRef {
    std::size_t tile, row;
    int sx, sy;
    auto operator<=>(const SampleRef&) const = default;
  };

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
  // Per tile, once made; nullptr before, and for ever for a tile without a free sample.
  // Published with release order, and each sample's state likewise, so that a reader that sees
  // a sample ready sees its ranges. The table owns them.
  std::unique_ptr<std::atomic<Tile*>[]> tiles_;
  std::vector<std::uint8_t> tile_has_free_;     // per tile: 1 when it holds a free sample
  std::size_t needed_ = 0;                      // free samples
  mutable std::atomic<std::size_t> filled_{0};  // free samples filled
  mutable std::atomic<std::size_t> made_{0};    // tiles made
  // Set while samples are missing, and let go once all are in. Shared with the threads filling a
  // sample at that moment.
  mutable std::shared_ptr<const Filler> filler_;
  mutable std::mutex fill_mutex_;
  std::filesystem::path cache_dir_;  // where the whole table is kept, if anywhere
  std::filesystem::path cache_file_;

  const std::uint16_t* sample_row(int sx, int sy) const {
    const std::size_t t = static_cast<std::size_t>(sy / kTile) * tiles_x_ + sx / kTile;
    Tile* tile = tiles_[t].load(std::memory_order_acquire);
    if (!tile)
      tile = &tile_at(t);
    const std::size_t r = static_cast<std::size_t>(sy % kTile) * kTile + sx % kTile;
    if (tile->state[r].load(std::memory_order_acquire) != kReady)
      fill_sample(*tile, r, sx, sy);
    return tile->ranges.get() + r * static_cast<std::size_t>(headings_);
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
  // The free sample a strided lookup of cell (cx, cy) answers from; false when none is.
  bool nearest_sample(int cx, int cy, int& sx, int& sy) const;
  // Tile t, made now if it is still missing.
  Tile& tile_at(std::size_t t) const;
  // Fills a sample of a tile if no thread has, or waits for the thread that is filling it.
  void fill_sample(Tile& tile, std::size_t row, int sx, int sy) const;
  // Fills a sample this thread has claimed (kFilling), and marks it ready.
  void write_sample(const Filler& filler, Tile& tile, std::size_t row, int sx, int sy,
                    std::vector<double>& ray) const;
  // Counts `n` samples filled; the one that fills the last lets the filler go and keeps the
  // table in the cache.
  void count_filled(std::size_t n) const;
  // Adds free sample (sx, sy) to `missing` unless it is ready.
  void add_if_missing(int sx, int sy, std::vector<SampleRef>& missing) const;
  // Fills the missing ones of these samples on all cores.
  void fill_samples(std::vector<SampleRef> samples) const;
  std::shared_ptr<const Filler> filler() const;
  // Puts in the missing samples of a stream `write` made from this very table (same layout,
  // occupancy and parameters, range data intact); false, and nothing changed, otherwise.
  bool load_tiles(std::istream& in) const;
};

}  // namespace hycar::localizer
