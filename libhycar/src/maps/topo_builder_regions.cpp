#include <CGAL/convex_hull_2.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "topo_builder.h"

namespace hycar::maps::topo_build {

void Builder::emit_regions(std::vector<Region>& regions) {
  struct Placed {
    const MapLabel* label;
    int room;
    int piece;
  };
  std::vector<Placed> placed;
  for (const auto& l : map_.labels()) {
    FH f = cdt_.locate(KPoint(l.position.x, l.position.y));
    if (f == nullptr || !inside(f))
      continue;
    placed.push_back({&l, f->info().room, find(f->info().piece)});
  }
  std::vector<int> alive;
  for (int p = 0; p < static_cast<int>(pieces_.size()); ++p) {
    if (pieces_[p].alive && find(p) == p)
      alive.push_back(p);
  }
  std::vector<Region> out;
  for (int p : alive) {
    Region r;
    r.room = pieces_[p].room;
    for (VH v : pieces_[p].cycle)
      r.polygon.push_back(to_t(v->point()));
    double a2 = 0, cx = 0, cy = 0;
    for (std::size_t i = 0; i < r.polygon.size(); ++i) {
      const auto& s = r.polygon[i];
      const auto& t = r.polygon[(i + 1) % r.polygon.size()];
      const double cross = s.x * t.y - t.x * s.y;
      a2 += cross;
      cx += (s.x + t.x) * cross;
      cy += (s.y + t.y) * cross;
    }
    r.area = a2 / 2;
    r.centroid = {cx / (3 * a2), cy / (3 * a2)};
    // The label standing in the region names it; otherwise the nearest one in its room does,
    // so that an open plan with a lobby and corridors keeps both names where they belong.
    const Placed* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const auto& pl : placed) {
      if (pl.room != r.room)
        continue;
      const double d = pl.piece == p ? -1.0
                                     : std::hypot(pl.label->position.x - r.centroid.x,
                                                  pl.label->position.y - r.centroid.y);
      if (d < best_d) {
        best_d = d;
        best = &pl;
      }
    }
    if (best)
      r.label = best->label->text;
    out.push_back(std::move(r));
  }
  // Ids in reading order of their rooms and centroids, so they stay put across runs.
  std::vector<std::size_t> order(out.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (out[a].room != out[b].room)
      return out[a].room < out[b].room;
    if (out[a].centroid.y != out[b].centroid.y)
      return out[a].centroid.y > out[b].centroid.y;
    return out[a].centroid.x < out[b].centroid.x;
  });
  std::map<std::string, int> uses, seen;
  for (const auto& r : out)
    ++uses[r.label];
  piece_region_.assign(pieces_.size(), -1);
  for (std::size_t k = 0; k < order.size(); ++k) {
    Region r = out[order[k]];
    r.id = static_cast<int>(k);
    if (r.label.empty()) {
      r.label = "region " + std::to_string(r.id);
    } else if (uses[r.label] > 1) {
      r.label += " #" + std::to_string(++seen[r.label]);
    }
    piece_region_[static_cast<std::size_t>(alive[order[k]])] = r.id;
    regions.push_back(std::move(r));
  }
}

int Builder::region_of_face(FH f) {
  return piece_region_[static_cast<std::size_t>(find(f->info().piece))];
}

void Builder::emit_edges(const std::vector<Region>& regions, std::vector<RegionEdge>& edges) {
  struct Piece2 {
    TPoint2D a, b;
    bool door;
  };
  std::map<std::pair<int, int>, std::vector<Piece2>> shared;
  for (FH f : faces_) {
    if (!inside(f))
      continue;
    for (int i = 0; i < 3; ++i) {
      FH n = f->neighbor(i);
      if (!inside(n))
        continue;
      const int a = region_of_face(f), b = region_of_face(n);
      if (a >= b)
        continue;
      shared[{a, b}].push_back({to_t(f->vertex(Cdtp::ccw(i))->point()),
                                to_t(f->vertex(Cdtp::cw(i))->point()), is_door(f, i)});
    }
  }
  const double diameter = 2 * grid_.robot_radius();
  for (auto& [pair, pieces] : shared) {
    RegionEdge e;
    e.from = pair.first;
    e.to = pair.second;
    // Chain collinear pieces that meet end to end into one portal each.
    std::vector<bool> used(pieces.size(), false);
    for (std::size_t s = 0; s < pieces.size(); ++s) {
      if (used[s])
        continue;
      used[s] = true;
      TPoint2D a = pieces[s].a, b = pieces[s].b;
      bool door = pieces[s].door;
      auto collinear_with = [&](const TPoint2D& p) {
        const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        return std::abs(cross) <= 1e-9 * std::max(1.0, std::hypot(b.x - a.x, b.y - a.y));
      };
      for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t t = 0; t < pieces.size(); ++t) {
          if (used[t])
            continue;
          const auto& q = pieces[t];
          if (!collinear_with(q.a) || !collinear_with(q.b))
            continue;
          if (q.a == b)
            b = q.b;
          else if (q.b == b)
            b = q.a;
          else if (q.a == a)
            a = q.b;
          else if (q.b == a)
            a = q.a;
          else
            continue;
          used[t] = grew = true;
          door = door || q.door;
        }
      }
      Portal p;
      p.segment = {a, b};
      p.width = std::hypot(b.x - a.x, b.y - a.y);
      p.door = door;
      p.traversable = p.width >= diameter;
      e.portals.push_back(p);
    }
    std::sort(e.portals.begin(), e.portals.end(),
              [](const Portal& x, const Portal& y) { return x.width > y.width; });
    const TPoint2D ca = regions[static_cast<std::size_t>(e.from)].centroid;
    const TPoint2D cb = regions[static_cast<std::size_t>(e.to)].centroid;
    double best = std::numeric_limits<double>::infinity();
    double best_any = best;
    for (const auto& p : e.portals) {
      const TPoint2D m{(p.segment.point1.x + p.segment.point2.x) / 2,
                       (p.segment.point1.y + p.segment.point2.y) / 2};
      const double w = std::hypot(m.x - ca.x, m.y - ca.y) + std::hypot(cb.x - m.x, cb.y - m.y);
      best_any = std::min(best_any, w);
      if (p.traversable)
        best = std::min(best, w);
    }
    e.traversable = std::isfinite(best);
    e.weight = e.traversable ? best : best_any;
    edges.push_back(std::move(e));
  }
}

void Builder::assign_cells(std::vector<Region>& regions, std::vector<std::int32_t>& cells) {
  const int w = grid_.width(), h = grid_.height();
  cv::Mat labels(h, w, CV_32SC1, cv::Scalar(-1));
  constexpr int kShift = 8;
  const double scale = (1 << kShift) / grid_.resolution();
  for (const auto& r : regions) {
    std::vector<cv::Point> pts;
    for (const auto& p : r.polygon) {
      pts.emplace_back(
          static_cast<int>(std::lround((p.x - grid_.x_min()) * scale - (1 << (kShift - 1)))),
          static_cast<int>(std::lround((p.y - grid_.y_min()) * scale - (1 << (kShift - 1)))));
    }
    const cv::Point* rings[] = {pts.data()};
    const int counts[] = {static_cast<int>(pts.size())};
    cv::fillPoly(labels, rings, counts, 1, cv::Scalar(r.id), cv::LINE_8, kShift);
  }
  cells.assign(grid_.cell_count(), -1);
  std::deque<std::size_t> queue;
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      const std::size_t idx = grid_.index(cx, cy);
      if (!grid_.is_free(cx, cy))
        continue;
      const int id = labels.at<std::int32_t>(cy, cx);
      if (id >= 0) {
        cells[idx] = id;
        queue.push_back(idx);
      }
    }
  }
  while (!queue.empty()) {
    const std::size_t idx = queue.front();
    queue.pop_front();
    const int cx = static_cast<int>(idx % static_cast<std::size_t>(w));
    const int cy = static_cast<int>(idx / static_cast<std::size_t>(w));
    const int nx[4] = {cx + 1, cx - 1, cx, cx};
    const int ny[4] = {cy, cy, cy + 1, cy - 1};
    for (int k = 0; k < 4; ++k) {
      if (!grid_.inside(nx[k], ny[k]) || !grid_.is_free(nx[k], ny[k]))
        continue;
      const std::size_t n = grid_.index(nx[k], ny[k]);
      if (cells[n] != -1)
        continue;
      cells[n] = cells[idx];
      queue.push_back(n);
    }
  }
  // Free cells cut off from every labelled one (slivers narrower than a cell) go to the
  // region whose centroid is nearest.
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      const std::size_t idx = grid_.index(cx, cy);
      if (!grid_.is_free(cx, cy) || cells[idx] != -1 || regions.empty())
        continue;
      const TPoint2D c = grid_.cell_center(cx, cy);
      double best = std::numeric_limits<double>::infinity();
      for (const auto& r : regions) {
        const double d = std::hypot(r.centroid.x - c.x, r.centroid.y - c.y);
        if (d < best) {
          best = d;
          cells[idx] = r.id;
        }
      }
    }
  }
  for (auto id : cells) {
    if (id >= 0)
      ++regions[static_cast<std::size_t>(id)].cell_count;
  }
}

}  // namespace hycar::maps::topo_build
