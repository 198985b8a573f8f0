#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <vector>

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
class ExpectedRangeTable final : public RangeOracle {
 public:
  // Throws InputError for out-of-range parameters and when no stride up to kMaxStride fits the
  // table in max_bytes.
  static ExpectedRangeTable build(const maps::GridMap& grid, double aperture, double max_range,
                                  int headings, std::size_t max_bytes);

  // The same table, shared: the runs of a batch build the same map and sensors again and
  // again, and a build costs seconds. The last few tables built in the process are kept, keyed
  // by the grid's contents and the parameters, so equal inputs give the very table `build`
  // would. Thread-safe: a thread asking for a table another is building waits for that one.
  //
  // With a cache directory, tables are also kept there between processes (TableCache): a table
  // found there is the one `build` would give, checked against the grid cell by cell.
  static std::shared_ptr<const ExpectedRangeTable> shared(
      const maps::GridMap& grid, double aperture, double max_range, int headings,
      std::size_t max_bytes, const std::filesystem::path& cache_dir = {});

  // The table as bytes, in this machine's byte order, for TableCache.
  void write(std::ostream& out) const;
  // A table written by `write`, if it is one built from this grid with these parameters;
  // nullptr for a stream from another grid, other parameters, another byte order or format
  // version, or one cut short.
  static std::shared_ptr<const ExpectedRangeTable> read(std::istream& in, const maps::GridMap& grid,
                                                        double aperture, double max_range,
                                                        int headings, std::size_t max_bytes);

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
    if (stride_ != 1)
      return lookup_strided(cx, cy, heading);
    // At stride 1 the sample index already says which cells are occupied.
    const std::uint32_t slot =
        slots_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(samples_x_) +
               static_cast<std::size_t>(cx)];
    return slot == kNoSlot ? 0.0 : range_at(slot, heading);
  }

  int stride() const { return stride_; }
  int headings() const { return headings_; }
  double max_range() const { return max_range_; }
  double aperture() const { return aperture_; }
  // The memory cap the table was built under, which chose its stride.
  std::size_t max_bytes_cap() const { return max_bytes_; }
  // Memory the table keeps (ranges, sample index and occupancy bits); not the transient
  // distance transform of the build.
  std::size_t bytes() const override;

  static constexpr int kMaxStride = 16;

 private:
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
  // One bit per grid cell, so that occupied cells read 0 even between samples.
  std::vector<std::uint64_t> free_bits_;
  // Per sample: its row in ranges_, or kNoSlot for an occupied sample.
  std::vector<std::uint32_t> slots_;
  std::vector<std::uint16_t> ranges_;

  // Marks an occupied sample in slots_.
  static constexpr std::uint32_t kNoSlot = 0xffffffffu;

  // The stored range of a slot for the nearest stored heading. Headings from particles stay
  // within a few turns of 0; far outside, std::remainder brings them back first.
  double range_at(std::uint32_t slot, double heading) const {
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
    return ranges_[static_cast<std::size_t>(slot) * static_cast<std::size_t>(headings_) +
                   static_cast<std::size_t>(k)] *
           unit_;
  }
  double lookup_strided(int cx, int cy, double heading) const;
  bool cell_free(int cx, int cy) const;
  long nearest_slot(int cx, int cy) const;
};

}  // namespace hycar::localizer
