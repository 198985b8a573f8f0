#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/convex_hull_2.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "hycar/maps/grid_map.h"
#include "hycar/maps/polygon_map.h"
#include "hycar/maps/topo_map.h"

namespace hycar::maps {
namespace {

using Kernel = CGAL::Epeck;
struct FaceInfo {
  int nesting = -1;  // number of free-space boundaries crossed from outside: odd is inside
  int room = -1;
  int piece = -1;
};
using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_intersections_tag>;
using Cdtp = CGAL::Constrained_triangulation_plus_2<Cdt>;
using KPoint = Kernel::Point_2;
using VH = Cdtp::Vertex_handle;
using FH = Cdtp::Face_handle;
using mrpt::math::TPoint2D;

enum class ConstraintKind { Boundary, Door, Cut };

double to_d(const Kernel::FT& v) {
  return CGAL::to_double(v);
}
TPoint2D to_t(const KPoint& p) {
  return {to_d(p.x()), to_d(p.y())};
}

class Builder {
 public:
  Builder(const PolygonMap& map, const GridMap& grid, const TopoOptions& options)
      : map_(map), grid_(grid), options_(options) {}

  TopoMap run(std::vector<Region>& regions, std::vector<RegionEdge>& edges,
              std::vector<std::int32_t>& cells) {
    insert_constraints();
    mark_domain();
    find_rooms();
    drop_degenerate_rooms();
    make_pieces();
    if (options_.decomposition == Decomposition::Convex)
      merge_convex();
    merge_small_pieces();
    emit_regions(regions);
    emit_edges(regions, edges);
    assign_cells(regions, cells);
    return {};
  }

 private:
  bool inside(FH f) const { return !cdt_.is_infinite(f) && f->info().nesting % 2 == 1; }

  std::vector<ConstraintKind> kinds_of(FH f, int i) const {
    std::vector<ConstraintKind> kinds;
    if (!cdt_.is_constrained({f, i}))
      return kinds;
    const VH va = f->vertex(Cdtp::cw(i)), vb = f->vertex(Cdtp::ccw(i));
    for (auto ctx : cdt_.contexts(va, vb)) {
      const auto it = kind_.find(ctx.id());
      if (it != kind_.end())
        kinds.push_back(it->second);
    }
    return kinds;
  }
  bool is_boundary(FH f, int i) const {
    const auto k = kinds_of(f, i);
    return std::count(k.begin(), k.end(), ConstraintKind::Boundary) % 2 == 1;
  }
  bool separates_rooms(FH f, int i) const { return !kinds_of(f, i).empty(); }
  bool is_door(FH f, int i) const {
    const auto k = kinds_of(f, i);
    return std::find(k.begin(), k.end(), ConstraintKind::Door) != k.end();
  }

  void insert_ring(const mrpt::math::TPolygon2D& ring, ConstraintKind kind) {
    std::vector<KPoint> pts;
    for (const auto& p : ring)
      pts.emplace_back(p.x, p.y);
    if (pts.size() < 3)
      return;
    kind_[cdt_.insert_constraint(pts.begin(), pts.end(), true)] = kind;
  }

  void insert_constraints() {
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

  // Flood fill from the outside: crossing a free-space boundary enters or leaves free space;
  // crossing a door or room outline does not.
  void mark_domain() {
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

  void find_rooms() {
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

  // A room of no area is the sliver between a door's line, exact, and the free-space boundary
  // beside it, rounded to doubles: a wide gap closed across a wall drawn at an angle left one
  // along the door, a region of its own that a robot could be sent to. Such rooms are taken out
  // of the free domain (their cells go to the room beside them) and the others renumbered.
  void drop_degenerate_rooms() {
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

  struct Piece {
    std::vector<VH> cycle;  // counter-clockwise
    int room = 0;
    bool alive = true;
  };

  void make_pieces() {
    for (FH f : faces_) {
      if (!inside(f))
        continue;
      f->info().piece = static_cast<int>(pieces_.size());
      pieces_.push_back({{f->vertex(0), f->vertex(1), f->vertex(2)}, f->info().room, true});
    }
    parent_.resize(pieces_.size());
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  int find(int p) { return parent_[p] == p ? p : parent_[p] = find(parent_[p]); }

  // P and Q glued along their shared edge; the collinear spikes left where they share more than
  // one edge are folded away.
  static std::vector<VH> glue(const std::vector<VH>& p, const std::vector<VH>& q, VH u, VH v) {
    auto edge_at = [](const std::vector<VH>& c, VH from, VH to) {
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (c[i] == from && c[(i + 1) % c.size()] == to)
          return i;
      }
      return std::size_t{0};
    };
    const std::size_t iu = edge_at(p, u, v);
    const std::size_t qu = edge_at(q, v, u) + 1;
    std::vector<VH> out;
    const std::size_t np = p.size(), nq = q.size();
    // In P the edge runs u -> v; walk P from v round to u, then Q from u round to v.
    for (std::size_t k = 1; k <= np; ++k)
      out.push_back(p[(iu + k) % np]);
    for (std::size_t k = 1; k + 1 < nq; ++k)
      out.push_back(q[(qu + k) % nq]);
    bool changed = true;
    while (changed && out.size() > 3) {
      changed = false;
      for (std::size_t i = 0; i < out.size() && out.size() > 3; ++i) {
        const std::size_t prev = (i + out.size() - 1) % out.size();
        const std::size_t next = (i + 1) % out.size();
        if (out[prev] == out[next]) {
          out.erase(out.begin() + static_cast<long>(std::max(i, next)));
          out.erase(out.begin() + static_cast<long>(std::min(i, next)));
          changed = true;
          break;
        }
      }
    }
    return out;
  }

  static bool simple(const std::vector<VH>& c) {
    std::set<VH> seen(c.begin(), c.end());
    return seen.size() == c.size() && c.size() >= 3;
  }

  // Convex up to `tolerance`: the convex hull exceeds the polygon by at most that fraction of
  // its area, so the notch a doorway leaves in a room wall does not split the room.
  bool nearly_convex(const std::vector<VH>& c) const {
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

  // Hertel-Mehlhorn: drop triangulation diagonals while the two parts they separate stay
  // convex together. Long diagonals go first, so the cuts that survive are short ones: the
  // narrow passages a person would call doorways.
  void merge_convex() {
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

  void unite(int keep, int gone, std::vector<VH> cycle) {
    pieces_[keep].cycle = std::move(cycle);
    pieces_[gone].alive = false;
    pieces_[gone].cycle.clear();
    parent_[gone] = keep;
  }

  double piece_area(const Piece& p) const {
    double a = 0;
    for (std::size_t i = 0; i < p.cycle.size(); ++i) {
      const auto s = to_t(p.cycle[i]->point());
      const auto t = to_t(p.cycle[(i + 1) % p.cycle.size()]->point());
      a += s.x * t.y - t.x * s.y;
    }
    return a / 2;
  }

  // In "rooms" mode every room is one piece; in "convex" mode only the slivers below
  // min_region_area are folded into the neighbour they share most boundary with.
  void merge_small_pieces() {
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

  void emit_regions(std::vector<Region>& regions) {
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

  int region_of_face(FH f) {
    return piece_region_[static_cast<std::size_t>(find(f->info().piece))];
  }

  void emit_edges(const std::vector<Region>& regions, std::vector<RegionEdge>& edges) {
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

  // Each free cell goes to the region its centre lies in; cells on a region border that the
  // rasteriser gave to nobody take the region of the nearest labelled free cell.
  void assign_cells(std::vector<Region>& regions, std::vector<std::int32_t>& cells) {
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

  const PolygonMap& map_;
  const GridMap& grid_;
  const TopoOptions& options_;
  Cdtp cdt_;
  std::map<Cdtp::Constraint_id, ConstraintKind> kind_;
  std::vector<FH> faces_;
  int room_count_ = 0;
  std::vector<Piece> pieces_;
  std::vector<int> parent_;
  std::vector<int> piece_region_;
};

}  // namespace

TopoMap TopoMap::build(const PolygonMap& map, const GridMap& grid, const TopoOptions& options) {
  TopoMap t;
  Builder(map, grid, options).run(t.regions_, t.edges_, t.cell_region_);
  return t;
}

std::size_t TopoMap::portal_count() const {
  std::size_t n = 0;
  for (const auto& e : edges_)
    n += e.portals.size();
  return n;
}

int TopoMap::region_at(const mrpt::math::TPoint2D& p, const GridMap& grid) const {
  const int cx = grid.cell_x(p.x), cy = grid.cell_y(p.y);
  if (!grid.inside(cx, cy))
    return -1;
  return cell_region_[grid.index(cx, cy)];
}

}  // namespace hycar::maps
