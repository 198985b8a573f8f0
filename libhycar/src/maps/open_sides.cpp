#include "hycar/maps/open_sides.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <tuple>

#include "hycar/maps/plane_vector.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using Kernel = CGAL::Epick;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel>;
using Tds =
    CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<Kernel>, FaceBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Face = Delaunay::Face_handle;
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

// Past this many samples the drawing is too large to be sampled at a door's spacing; its sides
// are left as drawn.
constexpr double kMaxSamples = 2e6;

// What a face is: not yet reached, the outside, or in a stretch being measured.
constexpr int kUnreached = 0;
constexpr int kOutside = 1;
constexpr int kStretch = 2;

bool along_a_wall(const SegmentGrid& walls, const TSegment2D& e, double eps) {
  for (std::size_t k : walls.near(e, eps)) {
    const TSegment2D& w = walls.segments()[k];
    if (plane::distance_to_segment(e.point1, w.point1, w.point2) <= eps &&
        plane::distance_to_segment(e.point2, w.point1, w.point2) <= eps)
      return true;
  }
  return false;
}

class OpenSideFinder {
 public:
  OpenSideFinder(double spacing, double widest) : short_(2 * spacing), widest_(widest) {}

  bool triangulate(const std::vector<TSegment2D>& walls, double spacing) {
    double samples = 0;
    for (const auto& s : walls)
      samples += s.length() / spacing + 1;
    if (samples > kMaxSamples)
      return false;
    // One at a time, in the walls' order: the triangulation of points in degenerate positions
    // (samples on a grid are cocircular) then depends on nothing but the drawing.
    Face hint;
    for (const auto& s : walls) {
      const int n = std::max(1, static_cast<int>(std::ceil(s.length() / spacing)));
      for (int k = 0; k <= n; ++k) {
        const double t = static_cast<double>(k) / n;
        const auto v = dt_.insert({s.point1.x + t * (s.point2.x - s.point1.x),
                                   s.point1.y + t * (s.point2.y - s.point1.y)},
                                  hint);
        hint = v->face();
      }
    }
    return dt_.dimension() == 2;
  }

  double hull_area() const {
    double area = 0;
    for (auto f = dt_.finite_faces_begin(); f != dt_.finite_faces_end(); ++f)
      area += area_of(f);
    return area;
  }

  // The disc's flood from beyond the walls: the faces it reaches are the outside.
  void flood() {
    std::deque<Face> queue;
    for (auto f = dt_.all_faces_begin(); f != dt_.all_faces_end(); ++f) {
      f->info() = dt_.is_infinite(f) ? kOutside : kUnreached;
      if (f->info() == kOutside)
        queue.push_back(f);
    }
    while (!queue.empty()) {
      const Face f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const Face n = f->neighbor(i);
        if (n->info() != kUnreached || !disc_passes(f, i))
          continue;
        n->info() = kOutside;
        queue.push_back(n);
      }
    }
  }

  // Sorts what the disc did not reach into stretches: one of at least `least` is kept
  // (kUnreached), a smaller one goes to the outside. Whether any was kept.
  bool sort_stretches(double least) {
    bool any = false;
    for (auto f = dt_.finite_faces_begin(); f != dt_.finite_faces_end(); ++f) {
      if (f->info() != kUnreached || !touches_outside(f))
        continue;
      std::vector<Face> stretch{f};
      f->info() = kStretch;
      double area = 0;
      for (std::size_t k = 0; k < stretch.size(); ++k) {
        const Face g = stretch[k];
        area += area_of(g);
        for (int j = 0; j < 3; ++j) {
          const Face m = g->neighbor(j);
          if (m->info() != kUnreached || length(g, j) <= short_)
            continue;
          m->info() = kStretch;
          stretch.push_back(m);
        }
      }
      const bool kept = area >= least;
      any = any || kept;
      // A kept stretch is marked apart from the unreached faces, so that it is not walked again.
      for (const Face g : stretch)
        g->info() = kept ? -1 : kOutside;
    }
    return any;
  }

  // Gives the outside the wedges the disc could not reach: a face on the outside's border goes
  // to the outside when that shortens the closing, the length of its border that lies along no
  // wall. Where a wall meets the closing at an acute angle (oliland's lobby wall, which runs on
  // below where a diagonal closing met it), the closing slides along the wall, face by face,
  // to the shortest line across: the 2.3 m between the column and the office wall above, not
  // the 6.9 m diagonal. A closing square to its walls, or across a doorway, is already the
  // shortest and stays.
  void peel_wedges(const SegmentGrid& walls, double eps) {
    std::deque<Face> queue;
    for (auto f = dt_.finite_faces_begin(); f != dt_.finite_faces_end(); ++f) {
      if (f->info() != kOutside)
        queue.push_back(f);
    }
    while (!queue.empty()) {
      const Face f = queue.front();
      queue.pop_front();
      if (f->info() == kOutside)
        continue;
      const std::vector<Face> peeled = peel_from(f, walls, eps);
      for (const Face g : peeled)
        g->info() = kOutside;
      for (const Face g : peeled) {
        for (int i = 0; i < 3; ++i) {
          const Face n = g->neighbor(i);
          if (!dt_.is_infinite(n) && n->info() != kOutside)
            queue.push_back(n);
        }
      }
    }
  }

  // The edges between the outside and the rest, but those along a wall.
  std::vector<TSegment2D> envelope_gaps(const SegmentGrid& walls, double eps) const {
    std::vector<TSegment2D> out;
    for (auto f = dt_.finite_faces_begin(); f != dt_.finite_faces_end(); ++f) {
      for (int i = 0; i < 3; ++i) {
        if (f->info() == kOutside || f->neighbor(i)->info() != kOutside)
          continue;
        const TSegment2D e = edge(f, i);
        if (!along_a_wall(walls, e, eps))
          out.push_back(e);
      }
    }
    return out;
  }

 private:
  double area_of(Face f) const { return std::abs(dt_.triangle(f).area()); }

  TSegment2D edge(Face f, int i) const {
    const auto& a = f->vertex(Delaunay::ccw(i))->point();
    const auto& b = f->vertex(Delaunay::cw(i))->point();
    return {{a.x(), a.y()}, {b.x(), b.y()}};
  }

  // The change in the closing's length with the faces `group` outside: their edges to the
  // outside leave it, their edges to the rest join it, and edges along a wall cost nothing.
  double closing_change(std::initializer_list<Face> group, const SegmentGrid& walls,
                        double eps) const {
    double change = 0;
    for (const Face f : group) {
      for (int i = 0; i < 3; ++i) {
        const Face n = f->neighbor(i);
        if (std::find(group.begin(), group.end(), n) != group.end())
          continue;
        const TSegment2D e = edge(f, i);
        const double cost = along_a_wall(walls, e, eps) ? 0 : e.length();
        change += n->info() == kOutside ? -cost : cost;
      }
    }
    return change;
  }

  // The faces to give the outside next from f, on the outside's border: f alone when that
  // shortens the closing, else f with the neighbour that shortens it most. (A wedge's face
  // between the closing and a column's corner lengthens it alone; with the face beyond it, the
  // closing comes off the diagonal.) Empty when neither does.
  std::vector<Face> peel_from(Face f, const SegmentGrid& walls, double eps) const {
    bool on_border = false;
    for (int i = 0; i < 3; ++i)
      on_border = on_border || f->neighbor(i)->info() == kOutside;
    if (!on_border)
      return {};
    if (closing_change({f}, walls, eps) < -eps)
      return {f};
    Face best;
    double best_change = -eps;
    for (int i = 0; i < 3; ++i) {
      const Face g = f->neighbor(i);
      if (dt_.is_infinite(g) || g->info() == kOutside)
        continue;
      const double change = closing_change({f, g}, walls, eps);
      if (change < best_change) {
        best_change = change;
        best = g;
      }
    }
    if (best == Face())
      return {};
    return {f, best};
  }

  double length(Face f, int i) const {
    return std::sqrt(CGAL::squared_distance(f->vertex(Delaunay::ccw(i))->point(),
                                            f->vertex(Delaunay::cw(i))->point()));
  }

  // Open to the outside across an edge wider than a wall's sampling: a face that meets the
  // outside only along walls (the corner of a room on the convex hull) starts no stretch.
  bool touches_outside(Face f) const {
    for (int i = 0; i < 3; ++i) {
      if (f->neighbor(i)->info() == kOutside && length(f, i) > short_)
        return true;
    }
    return false;
  }

  // The disc goes from f into its neighbour across edge i when the edge is wider than it and
  // the neighbour's empty circumcircle holds it.
  bool disc_passes(Face f, int i) const {
    const Face n = f->neighbor(i);
    if (dt_.is_infinite(n))
      return true;
    if (!dt_.is_infinite(f->vertex(Delaunay::ccw(i))) &&
        !dt_.is_infinite(f->vertex(Delaunay::cw(i))) && length(f, i) <= widest_)
      return false;
    const double r2 =
        CGAL::squared_radius(n->vertex(0)->point(), n->vertex(1)->point(), n->vertex(2)->point());
    return r2 > widest_ * widest_ / 4;
  }

  Delaunay dt_;
  double short_;
  double widest_;
};

}  // namespace

std::vector<TSegment2D> open_sides(const std::vector<TSegment2D>& walls, double spacing,
                                   double widest) {
  if (spacing <= 0 || widest <= 2 * spacing)
    return {};
  OpenSideFinder finder(spacing, widest);
  if (!finder.triangulate(walls, spacing))
    return {};
  finder.flood();
  if (!finder.sort_stretches(0.05 * finder.hull_area()))
    return {};
  const SegmentGrid grid(walls, std::max(spacing, 0.25));
  const double eps = 1e-6 + 1e-9 * widest;
  finder.peel_wedges(grid, eps);
  std::vector<TSegment2D> out = finder.envelope_gaps(grid, eps);
  for (auto& s : out) {
    if (std::tie(s.point2.x, s.point2.y) < std::tie(s.point1.x, s.point1.y))
      std::swap(s.point1, s.point2);
  }
  std::sort(out.begin(), out.end(), [](const TSegment2D& a, const TSegment2D& b) {
    return std::tie(a.point1.x, a.point1.y, a.point2.x, a.point2.y) <
           std::tie(b.point1.x, b.point1.y, b.point2.x, b.point2.y);
  });
  return out;
}

double hull_area(const std::vector<mrpt::math::TSegment2D>& lines) {
  std::vector<CGAL::Epick::Point_2> points, hull;
  for (const auto& l : lines) {
    points.emplace_back(l.point1.x, l.point1.y);
    points.emplace_back(l.point2.x, l.point2.y);
  }
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  return std::abs(CGAL::polygon_area_2(hull.begin(), hull.end(), CGAL::Epick()));
}

double smaller_extent(const std::vector<mrpt::math::TSegment2D>& lines) {
  std::vector<double> xs, ys;
  for (const auto& l : lines) {
    for (const TPoint2D& p : {l.point1, l.point2}) {
      xs.push_back(p.x);
      ys.push_back(p.y);
    }
  }
  auto span = [](std::vector<double>& v) {
    const auto lo =
        v.size() > 4 ? std::max(1L, static_cast<long>(0.02 * static_cast<double>(v.size()))) : 0L;
    const auto hi = static_cast<long>(v.size()) - 1 - lo;
    std::nth_element(v.begin(), v.begin() + lo, v.end());
    const double low = v[static_cast<std::size_t>(lo)];
    std::nth_element(v.begin(), v.begin() + hi, v.end());
    return v[static_cast<std::size_t>(hi)] - low;
  };
  return std::min(span(xs), span(ys));
}

}  // namespace hycar::maps
