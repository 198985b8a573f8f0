#include "hycar/maps/door_symbols.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using namespace plane;

constexpr double kPi = 3.14159265358979323846;
// How far from parallel a wall line may run along a doorway and still be cut, and how far from
// square a tick may cross it.
const double kParallelSine = std::sin(3.0 * kPi / 180.0);
const double kSquareCosine = std::cos(60.0 * kPi / 180.0);

// A wall line: path `path` of one of the drawing's two wall lists, its segment `k`.
struct SegmentRef {
  std::vector<Path>* list;
  std::size_t path, k;
  TPoint2D a, b;
};

// The part of a segment to take out, as parameters 0..1 from its first point.
struct Cut {
  std::size_t k;
  double from, to;
};

class DoorOpener {
 public:
  DoorOpener(DxfDrawing& d, const DxfOptions& o)
      : o_(o),
        tol_(std::max(o.snap_tolerance, 1e-6)),
        lists_{&d.walls, &d.centerline_walls},
        segments_(collect(lists_)),
        grid_(plain(segments_), std::max(o.door_max_width / 2, 0.25)) {}

  // Cuts the walls a swing's doorway runs along, and drops its jamb ticks; whether it cut one.
  bool open_swing(const mrpt::math::TSegment2D& door) {
    const double len = door.length();
    if (len <= tol_)
      return false;
    const TPoint2D u{(door.point2.x - door.point1.x) / len, (door.point2.y - door.point1.y) / len};
    bool cut = false;
    for (const std::size_t k : grid_.near(door, o_.max_wall_thickness + tol_)) {
      const SegmentRef& s = segments_[k];
      const TPoint2D d = minus(s.b, s.a);
      const double slen = norm(d);
      if (is_tick(s) || std::abs(cross(u, d)) > kParallelSine * slen)
        continue;
      // The segment's ends' places along the doorway's line.
      const double ta = dot(minus(s.a, door.point1), u), tb = dot(minus(s.b, door.point1), u);
      const double lo = std::max(std::min(ta, tb), 0.0), hi = std::min(std::max(ta, tb), len);
      // Only a wall that runs on through most of the doorway: the faces that stop at the jambs
      // of a doorway drawn as a gap are not cut.
      if (hi - lo < 0.8 * len)
        continue;
      const double from = (lo - ta) / (tb - ta), to = (hi - ta) / (tb - ta);
      // Beside the doorway, within a wall's thickness of it, where it runs along the doorway: a
      // swing drawn a degree or two off the wall's line leaves the wall's far end well off it.
      const double h_from = cross(u, minus(lerp(s.a, s.b, from), door.point1));
      const double h_to = cross(u, minus(lerp(s.a, s.b, to), door.point1));
      if (std::max(std::abs(h_from), std::abs(h_to)) > o_.max_wall_thickness + tol_)
        continue;
      add_cut(s, std::min(from, to), std::max(from, to));
      cut = true;
    }
    // The jambs of a doorway drawn as a gap are walls; only ticks across a cut wall are not.
    if (cut) {
      opened_.push_back({door.point1, door.point2});
      drop_ticks_at(door.point1, u, 0.0, len);
    }
    return cut;
  }

  // Two ticks across one wall line a door's width apart, with no swing between them: a doorway.
  // Returns how many doorways the ticks opened.
  int open_tick_pairs() {
    int opened = 0;
    std::map<const SegmentRef*, std::vector<std::pair<double, std::size_t>>> across;
    for (std::size_t t = 0; t < segments_.size(); ++t) {
      // The ticks a swing's doorway took stay candidates: a swing drawn short of its doorway
      // (hal9k's Kemilab door, a 0.4 m arc between ticks 0.7 m apart) leaves the rest to them.
      if (!is_tick(segments_[t]))
        continue;
      for (const std::size_t k : grid_.near(grid_.segments()[t], tol_)) {
        const SegmentRef& s = segments_[k];
        if (is_tick(s))
          continue;
        if (const auto at = crossing(segments_[t], s))
          across[&s].push_back({*at, t});
      }
    }
    for (auto& [s, ticks] : across) {
      std::sort(ticks.begin(), ticks.end());
      const double slen = norm(minus(s->b, s->a));
      for (std::size_t i = 0; i + 1 < ticks.size(); ++i) {
        const double width = (ticks[i + 1].first - ticks[i].first) * slen;
        if (width < o_.door_min_width || width > o_.door_max_width)
          continue;
        const TPoint2D p = lerp(s->a, s->b, ticks[i].first),
                       q = lerp(s->a, s->b, ticks[i + 1].first);
        if (mostly_open(p, q))
          continue;
        add_cut(*s, ticks[i].first, ticks[i + 1].first);
        dropped_.insert(key(segments_[ticks[i].second]));
        dropped_.insert(key(segments_[ticks[i + 1].second]));
        ++opened;
        ++i;
      }
    }
    return opened;
  }

  // A door-long line across one wall line, square to it and touching nothing else: a door
  // marker (Estate_Connect's 1 m strokes across each room's wall). The wall is cut over the
  // stroke's length, centred where it crosses.
  // Returns how many strokes opened a doorway.
  int open_strokes() {
    int opened = 0;
    for (std::size_t n = 0; n < segments_.size(); ++n) {
      const SegmentRef& t = segments_[n];
      const Path& p = (*t.list)[t.path];
      const double len = norm(minus(t.b, t.a));
      if (p.closed || p.points.size() != 2 || len < o_.door_min_width || len > o_.door_max_width ||
          dropped_.count(key(t)) || cuts_.count(key(t)))
        continue;
      std::vector<std::pair<const SegmentRef*, double>> crossed;
      bool loose = true;
      for (const std::size_t k : grid_.near(grid_.segments()[n], tol_)) {
        const SegmentRef& s = segments_[k];
        if (k == n)
          continue;
        if (distance_to(s, t.a) <= tol_ || distance_to(s, t.b) <= tol_) {
          loose = false;
          break;
        }
        if (const auto at = crossing(t, s))
          crossed.push_back({&s, *at});
      }
      if (!loose || crossed.empty() || !one_place(crossed))
        continue;
      for (const auto& [s, at] : crossed) {
        const double half = len / 2 / norm(minus(s->b, s->a));
        add_cut(*s, std::max(0.0, at - half), std::min(1.0, at + half));
      }
      dropped_.insert(key(t));
      ++opened;
    }
    return opened;
  }

  // Takes the cuts out of the wall lines and drops the ticks.
  void apply() {
    for (auto* list : lists_) {
      std::vector<Path> out;
      for (std::size_t i = 0; i < list->size(); ++i) {
        const Path& p = (*list)[i];
        if (dropped_.count({list, i}))
          continue;
        const auto it = cuts_.find({list, i});
        if (it == cuts_.end()) {
          out.push_back(p);
          continue;
        }
        for (Path& piece : cut_path(p, it->second))
          out.push_back(std::move(piece));
      }
      *list = std::move(out);
    }
  }

 private:
  static std::vector<SegmentRef> collect(const std::vector<std::vector<Path>*>& lists) {
    std::vector<SegmentRef> out;
    for (auto* list : lists) {
      for (std::size_t i = 0; i < list->size(); ++i) {
        const Path& p = (*list)[i];
        const std::size_t n = p.points.size();
        const std::size_t edges = p.closed ? n : n - 1;
        for (std::size_t k = 0; n >= 2 && k < edges; ++k) {
          const TPoint2D& a = p.points[k];
          const TPoint2D& b = p.points[(k + 1) % n];
          if (a != b)
            out.push_back({list, i, k, a, b});
        }
      }
    }
    return out;
  }
  static std::vector<mrpt::math::TSegment2D> plain(const std::vector<SegmentRef>& refs) {
    std::vector<mrpt::math::TSegment2D> out;
    for (const SegmentRef& r : refs)
      out.emplace_back(r.a, r.b);
    return out;
  }

  using Key = std::pair<const std::vector<Path>*, std::size_t>;
  static Key key(const SegmentRef& s) { return {s.list, s.path}; }

  // A short line on its own, no longer than a wall is thick: a jamb tick, if it crosses a wall.
  bool is_tick(const SegmentRef& s) const {
    const Path& p = (*s.list)[s.path];
    return !p.closed && p.points.size() == 2 && norm(minus(s.b, s.a)) <= o_.max_wall_thickness;
  }

  // Where tick t crosses wall segment s square, in the tick's middle and away from the wall
  // line's ends: the parameter along s.
  std::optional<double> crossing(const SegmentRef& t, const SegmentRef& s) const {
    const TPoint2D dt = minus(t.b, t.a), ds = minus(s.b, s.a);
    const double lt = norm(dt), ls = norm(ds);
    const double denom = cross(ds, dt);
    if (std::abs(dot(dt, ds)) > kSquareCosine * lt * ls || denom == 0)
      return std::nullopt;
    const TPoint2D r = minus(t.a, s.a);
    const double on_s = cross(r, dt) / denom, on_t = cross(r, ds) / denom;
    const double margin = tol_ / ls;
    if (on_t < 0.2 || on_t > 0.8 || on_s < margin || on_s > 1 - margin)
      return std::nullopt;
    return on_s;
  }

  static double distance_to(const SegmentRef& s, const TPoint2D& p) {
    return distance_to_segment(p, s.a, s.b);
  }

  // Whether the crossings are at one point: one wall line, or the coincident edges of the two
  // rooms either side of it.
  bool one_place(const std::vector<std::pair<const SegmentRef*, double>>& crossed) const {
    const TPoint2D first =
        lerp(crossed.front().first->a, crossed.front().first->b, crossed.front().second);
    return std::all_of(crossed.begin(), crossed.end(), [&](const auto& c) {
      return norm(minus(lerp(c.first->a, c.first->b, c.second), first)) <= tol_;
    });
  }

  // The ticks across the line through `origin` along `u` near its places `t0` and `t1`.
  void drop_ticks_at(const TPoint2D& origin, const TPoint2D& u, double t0, double t1) {
    const double window = std::max(o_.wall_thickness, 2 * tol_);
    const mrpt::math::TSegment2D along{{origin.x + u.x * t0, origin.y + u.y * t0},
                                       {origin.x + u.x * t1, origin.y + u.y * t1}};
    for (const std::size_t k : grid_.near(along, window + o_.max_wall_thickness)) {
      const SegmentRef& s = segments_[k];
      if (!is_tick(s))
        continue;
      const double ha = cross(u, minus(s.a, origin)), hb = cross(u, minus(s.b, origin));
      if ((ha > tol_ && hb > tol_) || (ha < -tol_ && hb < -tol_))
        continue;  // does not reach across the line
      const TPoint2D d = minus(s.b, s.a);
      if (std::abs(dot(d, u)) > kSquareCosine * norm(d))
        continue;
      const double at = dot(minus(lerp(s.a, s.b, 0.5), origin), u);
      if (std::abs(at - t0) <= window || std::abs(at - t1) <= window)
        dropped_.insert(key(s));
    }
  }

  // Whether a swing's doorway already spans most of the stretch from p to q.
  bool mostly_open(const TPoint2D& p, const TPoint2D& q) const {
    const double width = norm(minus(q, p));
    const TPoint2D u{(q.x - p.x) / width, (q.y - p.y) / width};
    return std::any_of(opened_.begin(), opened_.end(), [&](const mrpt::math::TSegment2D& o) {
      const double a = dot(minus(o.point1, p), u), b = dot(minus(o.point2, p), u);
      const double overlap = std::min(std::max(a, b), width) - std::max(std::min(a, b), 0.0);
      return overlap >= 0.8 * width &&
             std::abs(cross(u, minus(lerp(o.point1, o.point2, 0.5), p))) <= o_.max_wall_thickness;
    });
  }

  void add_cut(const SegmentRef& s, double from, double to) {
    cuts_[{s.list, s.path}].push_back({s.k, from, to});
    cut_ends_.push_back({lerp(s.a, s.b, from), lerp(s.a, s.b, to)});
  }

 public:
  // The leaves of doors drawn ajar that no swing claimed: hal9k draws some arcs 16 cm off their
  // hinges, and their leaves start at the ticks. A two-point line from a cut's end, leaning into
  // a room at 5 to 80 degrees to the wall, as long as the cut is wide to within 40 %.
  void drop_leaves_at_cuts() {
    const double reach = std::max(o_.wall_thickness / 2, 2 * tol_);
    for (const auto& cut : cut_ends_) {
      const TPoint2D w = minus(cut.point2, cut.point1);
      const double width = norm(w);
      if (width <= 0)
        continue;
      for (const TPoint2D& end : {cut.point1, cut.point2}) {
        for (const std::size_t k : grid_.near({end, end}, reach)) {
          const SegmentRef& s = segments_[k];
          const Path& p = (*s.list)[s.path];
          if (p.closed || p.points.size() != 2 || dropped_.count(key(s)) || cuts_.count(key(s)))
            continue;
          const TPoint2D d = minus(s.b, s.a);
          const double len = norm(d);
          const double sine = std::abs(cross(w, d)) / (width * len);
          if (len < 0.6 * width || len > 1.4 * width || sine < std::sin(5 * kPi / 180) ||
              sine > std::sin(80 * kPi / 180))
            continue;
          if (std::min(norm(minus(s.a, end)), norm(minus(s.b, end))) <= reach)
            dropped_.insert(key(s));
        }
      }
    }
  }

 private:
  // The pieces of p left when the cuts are taken out of its segments.
  std::vector<Path> cut_path(const Path& p, std::vector<Cut> cuts) const {
    std::sort(cuts.begin(), cuts.end(),
              [](const Cut& a, const Cut& b) { return a.k != b.k ? a.k < b.k : a.from < b.from; });
    // The two leaves of a double door cut one wall line over neighbouring stretches, which meet
    // or nearly so: what is left between them is no wall.
    std::vector<Cut> merged;
    for (const Cut& c : cuts) {
      const std::size_t n = p.points.size();
      const double len = norm(minus(p.points[(c.k + 1) % n], p.points[c.k]));
      if (!merged.empty() && merged.back().k == c.k && c.from <= merged.back().to + 2 * tol_ / len)
        merged.back().to = std::max(merged.back().to, c.to);
      else
        merged.push_back(c);
    }
    cuts = std::move(merged);
    const std::size_t n = p.points.size();
    const std::size_t edges = p.closed ? n : n - 1;
    std::vector<Path> pieces;
    Path current{{p.points.front()}, false, p.layer};
    auto close_piece = [&] {
      if (current.points.size() >= 2)
        pieces.push_back(current);
      current.points.clear();
    };
    std::size_t c = 0;
    for (std::size_t k = 0; k < edges; ++k) {
      const TPoint2D& a = p.points[k];
      const TPoint2D& b = p.points[(k + 1) % n];
      for (; c < cuts.size() && cuts[c].k == k; ++c) {
        current.points.push_back(lerp(a, b, cuts[c].from));
        close_piece();
        current.points.push_back(lerp(a, b, cuts[c].to));
      }
      current.points.push_back(b);
    }
    close_piece();
    // A closed path cut open: its last piece runs on into its first.
    if (p.closed && pieces.size() >= 2 &&
        pieces.back().points.back() == pieces.front().points.front()) {
      Path& last = pieces.back();
      last.points.insert(last.points.end(), pieces.front().points.begin() + 1,
                         pieces.front().points.end());
      pieces.erase(pieces.begin());
    }
    // Pieces of no length (a cut at a vertex) are no walls.
    pieces.erase(std::remove_if(pieces.begin(), pieces.end(),
                                [](const Path& q) {
                                  return std::all_of(
                                      q.points.begin(), q.points.end(),
                                      [&](const TPoint2D& v) { return v == q.points.front(); });
                                }),
                 pieces.end());
    return pieces;
  }

  const DxfOptions& o_;
  double tol_;
  std::vector<std::vector<Path>*> lists_;
  std::vector<SegmentRef> segments_;
  SegmentGrid grid_;  // segments_, bucketed, by the same indices
  std::map<Key, std::vector<Cut>> cuts_;
  std::set<Key> dropped_;
  std::vector<mrpt::math::TSegment2D> opened_;
  std::vector<mrpt::math::TSegment2D> cut_ends_;  // where each cut starts and ends
};

}  // namespace

void open_walls_at_doors(DxfDrawing& drawing, const DxfOptions& options) {
  DoorOpener opener(drawing, options);
  for (const Door& d : drawing.doors) {
    if (d.from_swing_arc && opener.open_swing(d.opening))
      ++drawing.door_symbols.swings_over_walls;
  }
  drawing.door_symbols.tick_pairs = opener.open_tick_pairs();
  drawing.door_symbols.strokes = opener.open_strokes();
  opener.drop_leaves_at_cuts();
  opener.apply();
}

}  // namespace hycar::maps
