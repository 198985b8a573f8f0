#include "hycar/maps/wall_snapping.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "hycar/core/cell_index.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;

// Hashes a cell of the uniform grids that bucket points, in unsigned arithmetic, which wraps where
// the signed products of a drawing far from the origin would overflow.
struct PairHash {
  std::size_t operator()(const std::pair<long, long>& c) const {
    return static_cast<std::size_t>(c.first) * 73856093U ^
           static_cast<std::size_t>(c.second) * 19349663U;
  }
};

// Where a dangling end lengthened along `extension` (from its tip) meets nothing, the nearest
// point of a line that passes within the extension's length beside the tip: a line drawn over
// another, a third of a millimetre off it, stops beside it, and lengthened it would run on
// beside it (oliland's stair core stood open so onto the office floor). Nothing when the
// lengthened end crosses a line, or when none is that near; `own` is the end's own piece.
std::optional<TPoint2D> beside_a_line(const SegmentGrid& lines,
                                      const mrpt::math::TSegment2D& extension,
                                      const mrpt::math::TSegment2D& own) {
  const TPoint2D tip = extension.point1;
  const double reach = extension.length();
  std::optional<TPoint2D> best;
  double best_d = reach;
  for (const std::size_t k : lines.near(extension, reach)) {
    const auto& s = lines.segments()[k];
    const bool is_own = (s.point1 == own.point1 && s.point2 == own.point2) ||
                        (s.point1 == own.point2 && s.point2 == own.point1);
    if (is_own)
      continue;
    if (plane::segments_meet(extension, s))
      return std::nullopt;
    const TPoint2D q = plane::nearest_on_segment(tip, s.point1, s.point2);
    const double d = plane::norm(plane::minus(tip, q));
    if (d <= best_d) {
      best_d = d;
      best = q;
    }
  }
  return best;
}

}  // namespace

// Closes the tiny gaps of hand-drawn plans: path ends within `tol` of each other are joined, an
// end within `tol` of another vertex moves onto it, and an end that meets nothing is lengthened
// by `tol`, so that a line stopping just short of a wall crosses it and closes the room; or, if
// lengthened it would still meet nothing, moves onto the nearest line within `tol` beside it.
void snap_and_extend(std::vector<Path>& paths, double tol) {
  if (tol <= 0)
    return;
  struct End {
    std::size_t path;
    bool back;
  };
  std::vector<End> ends;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (paths[i].closed || paths[i].points.size() < 2)
      continue;
    ends.push_back({i, false});
    ends.push_back({i, true});
  }
  auto point = [&](const End& e) -> TPoint2D& {
    auto& pts = paths[e.path].points;
    return e.back ? pts.back() : pts.front();
  };
  std::vector<std::size_t> parent(ends.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<std::size_t(std::size_t)> find = [&](std::size_t i) {
    return parent[i] == i ? i : parent[i] = find(parent[i]);
  };
  auto cell_of = [&](const TPoint2D& p) {
    return std::pair<long, long>{cell_index(p.x, tol), cell_index(p.y, tol)};
  };
  std::unordered_map<std::pair<long, long>, std::vector<std::size_t>, PairHash> grid;
  for (std::size_t i = 0; i < ends.size(); ++i)
    grid[cell_of(point(ends[i]))].push_back(i);
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const TPoint2D p = point(ends[i]);
    const auto [cx, cy] = cell_of(p);
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end())
          continue;
        for (std::size_t j : it->second) {
          const TPoint2D q = point(ends[j]);
          if (j != i && std::hypot(p.x - q.x, p.y - q.y) <= tol)
            parent[find(i)] = find(j);
        }
      }
    }
  }
  // Every vertex, so that a dangling end can land on a corner of a closed outline as well.
  std::unordered_map<std::pair<long, long>, std::vector<TPoint2D>, PairHash> vertices;
  for (const auto& p : paths) {
    for (const auto& q : p.points)
      vertices[cell_of(q)].push_back(q);
  }
  auto nearest_vertex = [&](const TPoint2D& p, const TPoint2D& own_neighbour) {
    const auto [cx, cy] = cell_of(p);
    std::optional<TPoint2D> best;
    double best_d = tol;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        auto it = vertices.find({cx + dx, cy + dy});
        if (it == vertices.end())
          continue;
        for (const auto& q : it->second) {
          const double d = std::hypot(p.x - q.x, p.y - q.y);
          if (q == p || q == own_neighbour || d > best_d)
            continue;
          best_d = d;
          best = q;
        }
      }
    }
    return best;
  };

  const SegmentGrid lines(segments_of(paths), std::max(1.0, tol));

  std::map<std::size_t, std::vector<std::size_t>> clusters;
  for (std::size_t i = 0; i < ends.size(); ++i)
    clusters[find(i)].push_back(i);
  for (auto& [root, members] : clusters) {
    if (members.size() >= 2) {
      const TPoint2D anchor = point(ends[members.front()]);
      for (std::size_t m : members)
        point(ends[m]) = anchor;
      continue;
    }
    const End& e = ends[members.front()];
    auto& pts = paths[e.path].points;
    const TPoint2D tip = e.back ? pts.back() : pts.front();
    const TPoint2D prev = e.back ? pts[pts.size() - 2] : pts[1];
    if (auto corner = nearest_vertex(tip, prev)) {
      point(e) = *corner;
      continue;
    }
    const double len = std::hypot(tip.x - prev.x, tip.y - prev.y);
    if (len <= 0)
      continue;
    const TPoint2D longer{tip.x + (tip.x - prev.x) / len * tol,
                          tip.y + (tip.y - prev.y) / len * tol};
    point(e) = beside_a_line(lines, {tip, longer}, {tip, prev}).value_or(longer);
  }
}

// Closes the near misses snap_and_extend cannot: a closed outline has no end to lengthen, so a
// partition drawn as the outline of its body that stops 3 mm short of the exterior wall leaves a
// 3 mm channel joining the rooms either side into one free face (office.dxf's Office 166 and 167
// were one room so). Every vertex of a closed outline within `tol` of another path's segment,
// but not on it, moves onto its nearest point there. The segments are found through a
// SegmentGrid of 1 m cells (`tol` when larger), whose memory grows with their length: bucketing
// each segment by its bounding box, as this did, took a stray diagonal line 56 km long to 23 GB
// before the kernel killed the process. A vertex already within 1e-9 m stays, so that pieces
// drawn face to face do not move by rounding noise.
void snap_outline_vertices(std::vector<Path>& paths, double tol) {
  if (tol <= 0)
    return;
  // Every edge, those of repeated points too, which a vertex may touch.
  std::vector<mrpt::math::TSegment2D> segments;
  std::vector<std::size_t> owner;  // the path of each segment
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const auto& pts = paths[i].points;
    const std::size_t n = pts.size();
    const std::size_t edges = paths[i].closed ? n : (n > 0 ? n - 1 : 0);
    for (std::size_t k = 0; k < edges; ++k) {
      segments.emplace_back(pts[k], pts[(k + 1) % n]);
      owner.push_back(i);
    }
  }
  const SegmentGrid grid(std::move(segments), std::max(1.0, tol));
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (!paths[i].closed)
      continue;
    for (TPoint2D& v : paths[i].points) {
      double best = tol;
      std::optional<TPoint2D> onto;
      for (const std::size_t s : grid.near({v, v}, tol)) {
        if (owner[s] == i)
          continue;
        const auto& g = grid.segments()[s];
        const double vx = g.point2.x - g.point1.x, vy = g.point2.y - g.point1.y;
        const double len2 = vx * vx + vy * vy;
        const double t =
            len2 > 0
                ? std::clamp(((v.x - g.point1.x) * vx + (v.y - g.point1.y) * vy) / len2, 0.0, 1.0)
                : 0;
        const TPoint2D q{g.point1.x + t * vx, g.point1.y + t * vy};
        const double d = std::hypot(v.x - q.x, v.y - q.y);
        if (d < 1e-9) {
          onto.reset();
          break;  // already touching this one
        }
        if (d <= best) {
          best = d;
          onto = q;
        }
      }
      if (onto)
        v = *onto;
    }
  }
}

// Moves each end of a swing's door within `tol` of a corner of the free space onto that corner.
// The door runs from the hinge to the swing's closed end, which is computed from the arc
// (centre plus radius at an angle), and the jambs' corners move when open wall ends are
// lengthened by snap_and_extend; in a plan drawn at any angle but a multiple of 90 degrees
// the door's end then lies beside the wall line by rounding, not on it, the door left a crack
// there, and the rooms either side were one. Door lines of door layers are drawn, not computed,
// and stay where they were drawn (trinity.dxf's stop a centimetre short of the walls, and its
// regions are what they are). Corners are bucketed in cells of tol.
void snap_door_ends(std::vector<Door>& doors, const std::vector<PolygonWithHoles>& free,
                    double tol) {
  if (tol <= 0)
    return;
  auto cell_of = [&](const TPoint2D& p) {
    return std::pair<long, long>{static_cast<long>(std::floor(p.x / tol)),
                                 static_cast<long>(std::floor(p.y / tol))};
  };
  std::unordered_map<std::pair<long, long>, std::vector<TPoint2D>, PairHash> corners;
  for (const auto& poly : free) {
    for (const auto& q : poly.outer)
      corners[cell_of(q)].push_back(q);
    for (const auto& h : poly.holes) {
      for (const auto& q : h)
        corners[cell_of(q)].push_back(q);
    }
  }
  auto snap = [&](TPoint2D& p) {
    const auto [cx, cy] = cell_of(p);
    double best = tol;
    std::optional<TPoint2D> onto;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = corners.find({cx + dx, cy + dy});
        if (it == corners.end())
          continue;
        for (const auto& q : it->second) {
          const double d = std::hypot(p.x - q.x, p.y - q.y);
          if (d <= best) {
            best = d;
            onto = q;
          }
        }
      }
    }
    if (onto)
      p = *onto;
  };
  for (Door& d : doors) {
    if (!d.from_swing_arc)
      continue;
    snap(d.opening.point1);
    snap(d.opening.point2);
  }
}

}  // namespace hycar::maps
