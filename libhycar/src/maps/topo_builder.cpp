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

bool Builder::is_boundary(FH f, int i) const {
  const auto k = kinds_of(f, i);
  return std::count(k.begin(), k.end(), ConstraintKind::Boundary) % 2 == 1;
}

void Builder::insert_ring(const mrpt::math::TPolygon2D& ring, ConstraintKind kind) {
  std::vector<KPoint> pts;
  for (const auto& p : ring)
    pts.emplace_back(p.x, p.y);
  if (pts.size() < 3)
    return;
  kind_[cdt_.insert_constraint(pts.begin(), pts.end(), true)] = kind;
}

void Builder::insert_constraints() {
  for (const auto& poly : map_.free_space()) {
    insert_ring(poly.outer, ConstraintKind::Boundary);
    for (const auto& h : poly.holes)
      insert_ring(h, ConstraintKind::Boundary);
  }
  for (const auto& d : map_.doors()) {
    const KPoint a(d.opening.point1.x, d.opening.point1.y);
    const KPoint b(d.opening.point2.x, d.opening.point2.y);
    if (a != b)
      kind_[cdt_.insert_constraint(a, b)] = ConstraintKind::Door;
  }
  for (const auto& outline : map_.region_outlines())
    insert_ring(outline, ConstraintKind::Cut);
}

void Builder::mark_domain() {
  std::deque<std::pair<FH, int>> queue{{cdt_.infinite_face(), 0}};
  while (!queue.empty()) {
    auto [start, level] = queue.front();
    queue.pop_front();
    if (start->info().nesting != -1)
      continue;
    std::deque<FH> region{start};
    start->info().nesting = level;
    while (!region.empty()) {
      FH f = region.front();
      region.pop_front();
      for (int i = 0; i < 3; ++i) {
        FH n = f->neighbor(i);
        if (n->info().nesting != -1)
          continue;
        if (is_boundary(f, i)) {
          queue.emplace_back(n, level + 1);
        } else {
          n->info().nesting = level;
          region.push_back(n);
        }
      }
    }
  }
}

void Builder::find_rooms() {
  for (FH f : cdt_.finite_face_handles())
    faces_.push_back(f);
  // Faces in a fixed geometric order, so region ids do not depend on memory layout.
  for (FH f : faces_)
    f->info().room = -1;
  for (FH seed : faces_) {
    if (!inside(seed) || seed->info().room != -1)
      continue;
    const int room = room_count_++;
    std::deque<FH> queue{seed};
    seed->info().room = room;
    while (!queue.empty()) {
      FH f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        FH n = f->neighbor(i);
        if (!inside(n) || n->info().room != -1 || separates_rooms(f, i))
          continue;
        n->info().room = room;
        queue.push_back(n);
      }
    }
  }
}

void Builder::drop_degenerate_rooms() {
  constexpr double kNoArea = 1e-6;  // m², a square millimetre: far below any grid cell
  std::vector<double> area(static_cast<std::size_t>(room_count_), 0.0);
  for (FH f : faces_) {
    if (inside(f))
      area[static_cast<std::size_t>(f->info().room)] += std::abs(to_d(cdt_.triangle(f).area()));
  }
  std::vector<int> renumbered(area.size(), -1);
  int kept = 0;
  for (std::size_t r = 0; r < area.size(); ++r) {
    if (area[r] >= kNoArea)
      renumbered[r] = kept++;
  }
  if (kept == room_count_)
    return;
  for (FH f : faces_) {
    if (!inside(f))
      continue;
    f->info().room = renumbered[static_cast<std::size_t>(f->info().room)];
    if (f->info().room < 0)
      f->info().nesting = 0;
  }
  room_count_ = kept;
}

void Builder::make_pieces() {
  for (FH f : faces_) {
    if (!inside(f))
      continue;
    f->info().piece = static_cast<int>(pieces_.size());
    pieces_.push_back({{f->vertex(0), f->vertex(1), f->vertex(2)}, f->info().room, true});
  }
  parent_.resize(pieces_.size());
  std::iota(parent_.begin(), parent_.end(), 0);
}

bool Builder::simple(const std::vector<VH>& c) {
  std::set<VH> seen(c.begin(), c.end());
  return seen.size() == c.size() && c.size() >= 3;
}

bool Builder::nearly_convex(const std::vector<VH>& c) const {
  if (!simple(c))
    return false;
  std::vector<KPoint> pts, hull;
  for (VH v : c)
    pts.push_back(v->point());
  bool strictly = true;
  for (std::size_t i = 0; i < pts.size() && strictly; ++i) {
    strictly = CGAL::orientation(pts[i], pts[(i + 1) % pts.size()], pts[(i + 2) % pts.size()]) !=
               CGAL::RIGHT_TURN;
  }
  if (strictly)
    return true;
  if (options_.convexity_tolerance <= 0)
    return false;
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  const double hull_area = to_d(CGAL::polygon_area_2(hull.begin(), hull.end(), Kernel()));
  const double area = to_d(CGAL::polygon_area_2(pts.begin(), pts.end(), Kernel()));
  return area > 0 && hull_area - area <= options_.convexity_tolerance * area;
}

void Builder::merge_convex() {
  struct Diagonal {
    FH f;
    int i;
    double length2;
  };
  std::vector<Diagonal> diagonals;
  for (FH f : faces_) {
    if (!inside(f))
      continue;
    for (int i = 0; i < 3; ++i) {
      FH n = f->neighbor(i);
      if (!inside(n) || cdt_.is_constrained({f, i}) || f->info().piece > n->info().piece)
        continue;
      const auto a = to_t(f->vertex(Cdtp::cw(i))->point());
      const auto b = to_t(f->vertex(Cdtp::ccw(i))->point());
      diagonals.push_back({f, i, (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)});
    }
  }
  std::stable_sort(diagonals.begin(), diagonals.end(),
                   [](const Diagonal& a, const Diagonal& b) { return a.length2 > b.length2; });
  for (const auto& d : diagonals) {
    const int a = find(d.f->info().piece);
    const int b = find(d.f->neighbor(d.i)->info().piece);
    if (a == b)
      continue;
    // In f (counter-clockwise) the edge opposite vertex i runs ccw(i) -> cw(i).
    const VH u = d.f->vertex(Cdtp::ccw(d.i)), v = d.f->vertex(Cdtp::cw(d.i));
    auto merged = glue(pieces_[a].cycle, pieces_[b].cycle, u, v);
    if (!nearly_convex(merged))
      continue;
    unite(a, b, std::move(merged));
  }
}

void Builder::unite(int keep, int gone, std::vector<VH> cycle) {
  pieces_[keep].cycle = std::move(cycle);
  pieces_[gone].alive = false;
  pieces_[gone].cycle.clear();
  parent_[gone] = keep;
}

double Builder::piece_area(const Piece& p) const {
  double a = 0;
  for (std::size_t i = 0; i < p.cycle.size(); ++i) {
    const auto s = to_t(p.cycle[i]->point());
    const auto t = to_t(p.cycle[(i + 1) % p.cycle.size()]->point());
    a += s.x * t.y - t.x * s.y;
  }
  return a / 2;
}

void Builder::merge_small_pieces() {
  const bool whole_rooms = options_.decomposition == Decomposition::Rooms;
  bool merged_any = true;
  while (merged_any) {
    merged_any = false;
    for (FH f : faces_) {
      if (!inside(f))
        continue;
      const int a = find(f->info().piece);
      if (!whole_rooms && piece_area(pieces_[a]) >= options_.min_region_area)
        continue;
      for (int i = 0; i < 3; ++i) {
        FH n = f->neighbor(i);
        if (!inside(n) || separates_rooms(f, i))
          continue;
        const int b = find(n->info().piece);
        if (a == b)
          continue;
        const VH u = f->vertex(Cdtp::ccw(i)), v = f->vertex(Cdtp::cw(i));
        auto merged = glue(pieces_[b].cycle, pieces_[a].cycle, v, u);
        if (!simple(merged))
          continue;
        unite(b, a, std::move(merged));
        merged_any = true;
        break;
      }
    }
  }
}

}  // namespace hycar::maps::topo_build
