#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace hycar::functional {

// Per-cell state of a grid kept only where something was written: square tiles of cells,
// allocated on first write. A robot's sensors reach a band along its path, a small part of a
// large floor, and one value per cell of a hospital wing's 13 million cells is hundreds of
// megabytes. Reads of a cell never written give T{}; writes keep their address for the
// store's lifetime (tiles never move), until clear().
template <class T>
class SparseCells {
 public:
  SparseCells(int width, int height)
      : width_(width),
        tiles_x_((width + kSide - 1) / kSide),
        tiles_(static_cast<std::size_t>(tiles_x_) * ((height + kSide - 1) / kSide)) {}

  // The cell, allocating its tile. Cells inside the grid only.
  T& at(int cx, int cy) {
    std::unique_ptr<T[]>& tile = tiles_[tile_of(cx, cy)];
    if (!tile)
      tile = std::make_unique<T[]>(kSide * kSide);
    return tile[offset_in_tile(cx, cy)];
  }
  T& at(std::size_t index) { return at(x_of(index), y_of(index)); }

  // The cell as stored, or T{} for one never written.
  T get(int cx, int cy) const {
    const std::unique_ptr<T[]>& tile = tiles_[tile_of(cx, cy)];
    return tile ? tile[offset_in_tile(cx, cy)] : T{};
  }

  void clear() {
    for (auto& tile : tiles_)
      tile.reset();
  }

  // Memory the tiles hold, for the benchmarks.
  std::size_t bytes() const {
    std::size_t n = tiles_.size() * sizeof(tiles_[0]);
    for (const auto& tile : tiles_)
      n += tile ? sizeof(T) * kSide * kSide : 0;
    return n;
  }

 private:
  // 64 x 64 cells: 3.2 m at 5 cm, a few tiles for a sonar ring's reach.
  static constexpr int kSide = 64;

  int x_of(std::size_t index) const { return static_cast<int>(index % width_); }
  int y_of(std::size_t index) const { return static_cast<int>(index / width_); }
  std::size_t tile_of(int cx, int cy) const {
    return static_cast<std::size_t>(cy / kSide) * tiles_x_ + cx / kSide;
  }
  static std::size_t offset_in_tile(int cx, int cy) {
    return static_cast<std::size_t>(cy % kSide) * kSide + cx % kSide;
  }

  int width_;
  int tiles_x_;
  std::vector<std::unique_ptr<T[]>> tiles_;
};

}  // namespace hycar::functional
