#pragma once

#include <mrpt/math/TSegment2D.h>

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace hycar::maps {

// Segments bucketed by square cells, so that finding the segments near another costs the
// length of that segment in cells instead of a pass over the drawing. Long segments are
// entered in every cell along them: memory grows with total line length over the cell size,
// and the constructor throws InputError past 1e8 half-cell steps (12 500 km of walls at 0.25 m).
class SegmentGrid {
 public:
  SegmentGrid(std::vector<mrpt::math::TSegment2D> segments, double cell);

  const std::vector<mrpt::math::TSegment2D>& segments() const { return segments_; }
  // Indices, ascending, of the segments that may come within `radius` of `s`: a superset,
  // to be tested exactly by the caller.
  std::vector<std::size_t> near(const mrpt::math::TSegment2D& s, double radius) const;

 private:
  struct Key {
    long x, y;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  Key key_of(double x, double y) const;
  // Calls f(cell) for cells along s, one step of half a cell at a time.
  template <class F>
  void along(const mrpt::math::TSegment2D& s, F&& f) const;

  std::vector<mrpt::math::TSegment2D> segments_;
  double cell_;
  std::unordered_map<Key, std::vector<std::size_t>, KeyHash> cells_;
};

}  // namespace hycar::maps
