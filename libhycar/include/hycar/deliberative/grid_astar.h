#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace hycar::deliberative {

// A cell path found on a grid: cell indices (cy * width + cx) from start to goal.
struct CellPath {
  bool found = false;
  std::vector<std::uint32_t> cells;
  double cost = 0;           // in cells: 1 per straight step, sqrt(2) per diagonal
  std::size_t expanded = 0;  // cells taken off the open list
};

// A* on an 8-connected grid with the octile heuristic, which is exact on an empty grid and so
// keeps the search optimal (consistent) while expanding as little as a grid heuristic can. A
// diagonal step needs both cells beside it free, so a path never squeezes between two obstacle
// cells that touch at a corner.
//
// The workspace (costs, parents, open/closed marks) lives as long as the searcher and is sized
// for the whole grid once; each search stamps the cells it touches instead of clearing the
// arrays, so a search that stays in a small corridor costs what it touches, not the grid size.
//
// Costs are integers (kStraight per straight step, kDiagonal per diagonal, sqrt(2) to 6 digits)
// so that equal costs are exactly equal. That matters: under the octile metric every cell of the
// parallelogram between start and goal has the same f, and only exact ties let the tie-break
// work. Ties are broken deterministically: equal f prefers the larger g (the deeper node, which
// walks straight to the goal instead of widening the plateau), then the lower index.
class GridAstar {
 public:
  GridAstar(int width, int height)
      : width_(width),
        height_(height),
        stamp_(static_cast<std::size_t>(width) * height, 0),
        g_(stamp_.size(), 0),
        parent_(stamp_.size(), 0) {}

  int width() const { return width_; }
  int height() const { return height_; }

  // The octile distance to a goal cell: exact on an empty grid, so it never overestimates and
  // A* with it returns an optimal path.
  static constexpr std::int64_t kStraight = 100000;
  static constexpr std::int64_t kDiagonal = 141421;

  struct Octile {
    int width, gx, gy;
    Octile(int w, std::uint32_t goal)
        : width(w), gx(static_cast<int>(goal % w)), gy(static_cast<int>(goal / w)) {}
    std::int64_t operator()(std::uint32_t cell) const {
      const int dx = std::abs(static_cast<int>(cell % width) - gx);
      const int dy = std::abs(static_cast<int>(cell / width) - gy);
      return kStraight * std::max(dx, dy) + (kDiagonal - kStraight) * std::min(dx, dy);
    }
  };

  // `passable(cell)` says whether a cell may be entered; start and goal must be passable.
  // `heuristic(cell)` estimates the cost to the goal in kStraight units; with one that may
  // overestimate
  // (a route's distance-to-go) the path is no longer guaranteed shortest, but the search stays
  // complete: it fails only when no passable path exists.
  template <class Passable, class Heuristic>
  CellPath search(std::uint32_t start, std::uint32_t goal, Passable&& passable,
                  Heuristic&& heuristic);
  template <class Passable>
  CellPath search(std::uint32_t start, std::uint32_t goal, Passable&& passable) {
    return search(start, goal, passable, Octile(width_, goal));
  }

  // The cells the last search expanded, in the order it expanded them.
  const std::vector<std::uint32_t>& expanded() const { return expanded_; }

 private:
  struct Entry {
    std::int64_t f;
    std::int64_t g;
    std::uint32_t cell;
  };
  struct Worse {
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.f != b.f)
        return a.f > b.f;
      if (a.g != b.g)
        return a.g < b.g;
      return a.cell > b.cell;
    }
  };

  void next_generation() {
    // Two stamps a search (open, closed); on wrap-around the arrays are cleared once.
    if (generation_ >= 0xFFFFFFF0u) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      generation_ = 0;
    }
    generation_ += 2;
  }

  int width_;
  int height_;
  std::uint32_t generation_ = 0;
  std::vector<std::uint32_t> stamp_;  // == generation_: open, generation_ + 1: closed
  std::vector<std::int64_t> g_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> expanded_;
  std::vector<Entry> heap_;  // a binary heap (std::push_heap), kept between searches
};

template <class Passable, class Heuristic>
CellPath GridAstar::search(std::uint32_t start, std::uint32_t goal, Passable&& passable,
                           Heuristic&& heuristic) {
  CellPath out;
  expanded_.clear();
  if (!passable(start) || !passable(goal))
    return out;
  next_generation();
  const std::uint32_t open = generation_, closed = generation_ + 1;

  heap_.clear();
  const auto push = [this](const Entry& e) {
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), Worse{});
  };
  stamp_[start] = open;
  g_[start] = 0;
  parent_[start] = start;
  push({heuristic(start), 0, start});

  const int w = width_;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), Worse{});
    const Entry e = heap_.back();
    heap_.pop_back();
    const std::uint32_t c = e.cell;
    if (stamp_[c] == closed || e.g > g_[c])
      continue;  // a stale duplicate
    stamp_[c] = closed;
    expanded_.push_back(c);
    if (c == goal)
      break;
    const int cx = static_cast<int>(c % w), cy = static_cast<int>(c / w);
    // Straight neighbours first: their passability decides the diagonals.
    bool free4[4] = {false, false, false, false};  // -x, +x, -y, +y
    const int sx[4] = {-1, 1, 0, 0}, sy[4] = {0, 0, -1, 1};
    for (int k = 0; k < 4; ++k) {
      const int nx = cx + sx[k], ny = cy + sy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= height_)
        continue;
      const std::uint32_t n = static_cast<std::uint32_t>(ny * w + nx);
      if (!passable(n))
        continue;
      free4[k] = true;
      if (stamp_[n] == closed)
        continue;
      const std::int64_t g = e.g + kStraight;
      if (stamp_[n] != open || g < g_[n]) {
        stamp_[n] = open;
        g_[n] = g;
        parent_[n] = c;
        push({g + heuristic(n), g, n});
      }
    }
    for (int k = 0; k < 4; ++k) {
      const int ix = k & 1 ? 1 : 0, iy = k & 2 ? 3 : 2;  // x side, y side
      if (!free4[ix] || !free4[iy])
        continue;
      const int nx = cx + sx[ix], ny = cy + sy[iy];
      const std::uint32_t n = static_cast<std::uint32_t>(ny * w + nx);
      if (!passable(n) || stamp_[n] == closed)
        continue;
      const std::int64_t g = e.g + kDiagonal;
      if (stamp_[n] != open || g < g_[n]) {
        stamp_[n] = open;
        g_[n] = g;
        parent_[n] = c;
        push({g + heuristic(n), g, n});
      }
    }
  }
  out.expanded = expanded_.size();
  if (stamp_[goal] == closed) {
    out.found = true;
    out.cost = static_cast<double>(g_[goal]) / kStraight;
    for (std::uint32_t c = goal;; c = parent_[c]) {
      out.cells.push_back(c);
      if (c == start)
        break;
    }
    std::reverse(out.cells.begin(), out.cells.end());
  }
  return out;
}

}  // namespace hycar::deliberative
