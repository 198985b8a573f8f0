// Cutting an imported model's triangles at a height into closed outlines (slice_mesh, see
// model_import.h): each triangle's cut segment, points welded, segments chained into rings.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

#include "hycar/core/cell_index.h"
#include "simrob3d/model_import.h"

namespace simrob3d {
namespace {

// Cut points closer than this are one point: far below any wall thickness, far above the
// rounding of float model coordinates (about 1e-7 m at a few metres).
constexpr double kWeld = 1e-6;

using P3 = ModelPoint;
using Triangle = ModelTriangle;

// Cut points merged within kWeld: a grid of kWeld cells, each point looked up in its cell's
// neighbourhood so that two nearly equal points on either side of a cell border still meet.
class Welder {
 public:
  std::uint32_t add(double x, double y) {
    const std::int64_t cx = hycar::cell_index(x, kWeld);
    const std::int64_t cy = hycar::cell_index(y, kWeld);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end())
          continue;
        for (const auto id : it->second) {
          if (std::fabs(points_[id].x - x) <= kWeld && std::fabs(points_[id].y - y) <= kWeld)
            return id;
        }
      }
    }
    const auto id = static_cast<std::uint32_t>(points_.size());
    points_.push_back({x, y});
    cells_[key(cx, cy)].push_back(id);
    return id;
  }
  const std::vector<mrpt::math::TPoint2D>& points() const { return points_; }

 private:
  static std::uint64_t key(std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull) ^
           static_cast<std::uint64_t>(cy);
  }
  std::vector<mrpt::math::TPoint2D> points_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

struct Segment {
  std::uint32_t from, to;
};

bool lex_less(const P3& a, const P3& b) {
  if (a.x != b.x)
    return a.x < b.x;
  if (a.y != b.y)
    return a.y < b.y;
  return a.z < b.z;
}

// Where an edge with one end above and one below the plane meets it. The ends are taken in a
// fixed order so that the two triangles sharing the edge compute the very same point, and a
// vertex lying on the plane is returned exactly.
mrpt::math::TPoint2D cut(P3 a, P3 b, double z0) {
  if (lex_less(b, a))
    std::swap(a, b);
  if (a.z == z0)
    return {a.x, a.y};
  if (b.z == z0)
    return {b.x, b.y};
  const double t = (z0 - a.z) / (b.z - a.z);
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

// Cuts every triangle with z = z0. A vertex on the plane counts as above it (the plane is
// lowered by an infinitesimal), so each vertex is on exactly one side, each triangle is cut
// along at most one segment, and the segments of a closed surface meet end to end. Segments
// run with the triangle's front on their right: counter-clockwise around a solid.
std::vector<Segment> cut_all(const std::vector<Triangle>& triangles, double z0, Welder& welder) {
  std::vector<Segment> segments;
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& t : triangles) {
    bool above[3];
    int n_above = 0;
    for (int i = 0; i < 3; ++i) {
      above[i] = t.p[i].z >= z0;
      n_above += above[i];
    }
    if (n_above == 0 || n_above == 3)
      continue;
    // Walking the edges in winding order: the edge going down gives the start, the edge going
    // back up gives the end.
    mrpt::math::TPoint2D down{}, up{};
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if (above[i] && !above[j])
        down = cut(t.p[i], t.p[j], z0);
      else if (!above[i] && above[j])
        up = cut(t.p[i], t.p[j], z0);
    }
    const std::uint32_t a = welder.add(down.x, down.y);
    const std::uint32_t b = welder.add(up.x, up.y);
    // A triangle touching the plane at one vertex cuts a point, not a segment; the same
    // segment twice (a duplicated face) would only make a zero-area ring.
    if (a == b || !seen.emplace(a, b).second)
      continue;
    segments.push_back({a, b});
  }
  return segments;
}

// Chains segments into closed rings. At a vertex where several rings meet (solids touching at a
// corner) the walk takes the sharpest left turn, which keeps it on the boundary of the solid it
// is going round; a face wound the wrong way is followed backwards when nothing else continues
// the chain.
class Chainer {
 public:
  Chainer(const std::vector<mrpt::math::TPoint2D>& points, const std::vector<Segment>& segments)
      : points_(points), segments_(segments), used_(segments.size(), false) {
    out_.resize(points.size());
    in_.resize(points.size());
    for (std::uint32_t s = 0; s < segments.size(); ++s) {
      out_[segments[s].from].push_back(s);
      in_[segments[s].to].push_back(s);
    }
  }

  // Closed rings as vertex ids; `open` counts the chains that could not be closed.
  std::vector<std::vector<std::uint32_t>> rings(int& open) {
    std::vector<std::vector<std::uint32_t>> result;
    open = 0;
    for (std::uint32_t s = 0; s < segments_.size(); ++s) {
      if (used_[s])
        continue;
      used_[s] = true;
      const std::uint32_t start = segments_[s].from;
      std::vector<std::uint32_t> ring{start};
      std::uint32_t prev = start, cur = segments_[s].to;
      bool closed = false;
      while (true) {
        if (cur == start) {
          closed = true;
          break;
        }
        ring.push_back(cur);
        const auto next = step(prev, cur);
        if (!next)
          break;
        prev = cur;
        cur = *next;
      }
      if (closed) {
        result.push_back(std::move(ring));
      } else {
        // Use up the rest of the chain behind the start too, so it counts once.
        std::uint32_t back = start;
        while (true) {
          const auto prior = unused_touching(back);
          if (!prior)
            break;
          back = *prior;
        }
        ++open;
      }
    }
    return result;
  }

 private:
  // The far end of the unused segment chosen to leave `cur`, arriving from `prev`.
  std::optional<std::uint32_t> step(std::uint32_t prev, std::uint32_t cur) {
    const double in_x = points_[prev].x - points_[cur].x, in_y = points_[prev].y - points_[cur].y;
    const double back_angle = std::atan2(in_y, in_x);
    std::optional<std::uint32_t> best_seg;
    std::uint32_t best_end = 0;
    double best_turn = std::numeric_limits<double>::infinity();
    auto consider = [&](std::uint32_t s, std::uint32_t end) {
      const double a = std::atan2(points_[end].y - points_[cur].y, points_[end].x - points_[cur].x);
      // Clockwise angle from the way back to the candidate; straight back is the last resort.
      double turn = back_angle - a;
      while (turn <= 0)
        turn += 2 * std::numbers::pi;
      while (turn > 2 * std::numbers::pi)
        turn -= 2 * std::numbers::pi;
      if (turn < best_turn) {
        best_turn = turn;
        best_seg = s;
        best_end = end;
      }
    };
    for (const auto s : out_[cur]) {
      if (!used_[s])
        consider(s, segments_[s].to);
    }
    if (!best_seg) {
      for (const auto s : in_[cur]) {
        if (!used_[s])
          consider(s, segments_[s].from);
      }
    }
    if (!best_seg)
      return std::nullopt;
    used_[*best_seg] = true;
    return best_end;
  }

  std::optional<std::uint32_t> unused_touching(std::uint32_t v) {
    for (const auto s : in_[v]) {
      if (!used_[s]) {
        used_[s] = true;
        return segments_[s].from;
      }
    }
    for (const auto s : out_[v]) {
      if (!used_[s]) {
        used_[s] = true;
        return segments_[s].to;
      }
    }
    return std::nullopt;
  }

  const std::vector<mrpt::math::TPoint2D>& points_;
  const std::vector<Segment>& segments_;
  std::vector<bool> used_;
  std::vector<std::vector<std::uint32_t>> out_, in_;
};

// Drops vertices that lie on the edge joining their neighbours (every triangle edge crossing a
// flat wall leaves one), so a straight wall comes out as one edge. Each dropped vertex stays
// within kWeld of the edge that replaces it, however many go in a row.
std::vector<std::uint32_t> without_collinear(std::vector<std::uint32_t> ring,
                                             const std::vector<mrpt::math::TPoint2D>& pts) {
  if (ring.size() < 3)
    return ring;
  // The lowest point is a corner of the ring's hull, so it is kept and anchors the pass.
  std::rotate(ring.begin(),
              std::min_element(ring.begin(), ring.end(),
                               [&](std::uint32_t a, std::uint32_t b) {
                                 return pts[a].x < pts[b].x ||
                                        (pts[a].x == pts[b].x && pts[a].y < pts[b].y);
                               }),
              ring.end());
  auto on_edge = [&](std::uint32_t p, std::uint32_t a, std::uint32_t c) {
    const double ex = pts[c].x - pts[a].x, ey = pts[c].y - pts[a].y;
    const double px = pts[p].x - pts[a].x, py = pts[p].y - pts[a].y;
    const double len2 = ex * ex + ey * ey;
    if (len2 == 0)
      return false;
    // Along the edge, not beyond its ends: a spike back along the same line stays.
    const double along = px * ex + py * ey;
    return along >= 0 && along <= len2 && std::fabs(px * ey - py * ex) <= kWeld * std::sqrt(len2);
  };
  std::vector<std::uint32_t> kept{ring[0]}, dropped;
  const std::size_t n = ring.size();
  for (std::size_t i = 1; i < n; ++i) {
    const std::uint32_t a = kept.back(), c = ring[(i + 1) % n];
    const bool straight =
        on_edge(ring[i], a, c) && std::all_of(dropped.begin(), dropped.end(),
                                              [&](std::uint32_t d) { return on_edge(d, a, c); });
    if (straight) {
      dropped.push_back(ring[i]);
    } else {
      kept.push_back(ring[i]);
      dropped.clear();
    }
  }
  return kept;
}

}  // namespace

std::vector<Ring> slice_mesh(const ModelMesh& mesh, double height, int* open_chains) {
  Welder welder;
  const std::vector<Segment> segments = cut_all(mesh.triangles, mesh.floor + height, welder);
  const auto& pts = welder.points();
  int open = 0;
  const auto id_rings = Chainer(pts, segments).rings(open);
  if (open_chains != nullptr)
    *open_chains = open;

  std::vector<Ring> rings;
  std::set<std::vector<std::uint32_t>> distinct;
  for (auto ids : id_rings) {
    ids = without_collinear(std::move(ids), pts);
    if (ids.size() < 3)
      continue;
    Ring ring;
    for (const auto id : ids)
      ring.push_back(pts[id]);
    const double area = ring_area(ring);
    // A ring enclosing less than a weld cell is a sliver of a degenerate face, not geometry.
    if (std::fabs(area) <= kWeld * kWeld)
      continue;
    if (area < 0) {
      std::reverse(ring.begin(), ring.end());
      std::reverse(ids.begin(), ids.end());
    }
    // The same outline twice (a face modelled double-sided, or an object duplicated) is one.
    std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
    if (!distinct.insert(ids).second)
      continue;
    rings.push_back(std::move(ring));
  }
  return rings;
}

}  // namespace simrob3d
