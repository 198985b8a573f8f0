#include "hycar/maps/wall_gaps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/dxf_options.h"
#include "hycar/maps/plane_vector.h"
#include "hycar/maps/segment_grid.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;
using namespace plane;
using mrpt::math::TSegment2D;

constexpr double kPi = 3.14159265358979323846;
// How far from parallel the faces of a double-line wall may run, and from square a jamb.
const double kAimCosine = std::cos(10.0 * kPi / 180.0);
const double kSquareSine = std::sin(10.0 * kPi / 180.0);
// How far from straight two wall ends may point at each other across their opening, and from
// square the faces of an end may stop: a front that turns at a column between two of its
// stretches (oliland's west front turns 10 degrees) stops square to the column, not to itself.
const double kTurn = 15.0 * kPi / 180.0;
const double kFacingCosine = std::cos(kTurn);
const double kCutSine = std::sin(kTurn);

double distance_to(const TSegment2D& s, const TPoint2D& p) {
  return distance_to_segment(p, s.point1, s.point2);
}

// Where a wall stops. `at` is on the wall's axis; the body goes on for `reach` beyond it.
struct End {
  TPoint2D at;
  TPoint2D dir;  // unit, out of the wall into the opening
  double half_width = 0;
  double reach = 0;
  std::vector<std::size_t> own;    // segments that make the end, not obstacles in its opening
  std::optional<TSegment2D> cap;   // the jamb to close faces that stop open
  std::optional<TSegment2D> jamb;  // the jamb, drawn or cap, whose middle `at` is
};

class GapFinder {
 public:
  GapFinder(const std::vector<Path>& faces, const std::vector<Path>& centre_lines,
            const DxfOptions& o, const std::vector<bool>& piers)
      : o_(o),
        eps_(std::max(o.snap_tolerance, 1e-6) * 1.01),
        grid_(collect(faces, centre_lines, piers), std::max({o.door_max_width / 2, 0.25})) {}

  std::vector<End> ends() {
    std::vector<End> out;
    std::vector<End> face_ends;
    for (const auto& [path, ids] : path_segments_) {
      const Path& p = *paths_[path];
      if (p.closed)
        continue;
      for (bool back : {false, true}) {
        const std::size_t k = back ? ids.back() : ids.front();
        const TSegment2D& s = grid_.segments()[k];
        const TPoint2D tip = back ? s.point2 : s.point1, from = back ? s.point1 : s.point2;
        if (!free_at(tip, {k}, true))
          continue;
        End e{tip, unit(minus(tip, from)), 0, 0, {k}, {}, {}};
        if (centre_[path]) {
          e.half_width = e.reach = o_.wall_thickness / 2;
          out.push_back(std::move(e));
        } else {
          face_ends.push_back(std::move(e));
        }
      }
    }
    add_open_ends(face_ends, out);
    add_capped_ends(out);
    return out;
  }

  const std::vector<TSegment2D>& segments() const { return grid_.segments(); }

  // Something of the walls in the opening between a and b: a line across it, or one within its
  // band (the glazing of a window).
  bool obstructed(const End& a, const End& b) const {
    const TSegment2D gap{a.at, b.at};
    const double len = gap.length();
    const TPoint2D u = unit(minus(b.at, a.at));
    const double band = std::max(a.half_width, b.half_width);
    for (std::size_t k : grid_.near(gap, band)) {
      if (std::find(a.own.begin(), a.own.end(), k) != a.own.end() ||
          std::find(b.own.begin(), b.own.end(), k) != b.own.end())
        continue;
      const TSegment2D& s = grid_.segments()[k];
      if (segments_meet(gap, s))
        return true;
      for (const TPoint2D& p : {s.point1, s.point2, midpoint(s.point1, s.point2)}) {
        const TPoint2D rel = minus(p, a.at);
        const double along = dot(rel, u), across = std::abs(cross(u, rel));
        if (along > eps_ && along < len - eps_ && across < band - eps_)
          return true;
      }
    }
    return false;
  }

 private:
  std::vector<TSegment2D> collect(const std::vector<Path>& faces,
                                  const std::vector<Path>& centre_lines,
                                  const std::vector<bool>& piers) {
    std::vector<TSegment2D> out;
    auto add = [&](const Path& p, bool centre, bool pier) {
      const std::size_t index = paths_.size();
      paths_.push_back(&p);
      centre_.push_back(centre);
      for (const TSegment2D& s : p.segments()) {
        path_segments_[index].push_back(out.size());
        segment_centre_.push_back(centre);
        segment_pier_.push_back(pier);
        incident_[{s.point1.x, s.point1.y}].push_back(out.size());
        incident_[{s.point2.x, s.point2.y}].push_back(out.size());
        out.push_back(s);
      }
    };
    for (std::size_t i = 0; i < faces.size(); ++i)
      add(faces[i], false, i < piers.size() && piers[i]);
    for (const Path& p : centre_lines)
      add(p, true, false);
    return out;
  }

  // No wall line but `own` ends at or passes within snapping distance of p. With
  // `duplicates_own`, lines drawn over the first of `own`, in line with it, count as it: plans
  // of one closed outline per room draw each shared wall twice, and a doorway cut through both
  // (Estate_Connect's outer wall) leaves two ends at each jamb.
  bool free_at(const TPoint2D& p, const std::vector<std::size_t>& own,
               bool duplicates_own = false) const {
    for (std::size_t k : grid_.near({p, p}, eps_)) {
      if (std::find(own.begin(), own.end(), k) != own.end() ||
          distance_to(grid_.segments()[k], p) > eps_)
        continue;
      if (duplicates_own && in_line(grid_.segments()[k], grid_.segments()[own.front()]))
        continue;
      return false;
    }
    return true;
  }

  // Whether both ends of s lie on the line through t.
  bool in_line(const TSegment2D& s, const TSegment2D& t) const {
    const TPoint2D u = unit(minus(t.point2, t.point1));
    return std::abs(cross(u, minus(s.point1, t.point1))) <= eps_ &&
           std::abs(cross(u, minus(s.point2, t.point1))) <= eps_;
  }

  // Two faces that stop side by side, a wall's thickness apart, without a jamb between them.
  void add_open_ends(const std::vector<End>& face_ends, std::vector<End>& out) const {
    for (std::size_t i = 0; i < face_ends.size(); ++i) {
      const End& a = face_ends[i];
      std::optional<std::size_t> best;
      double best_d = o_.max_wall_thickness;
      for (std::size_t j = 0; j < face_ends.size(); ++j) {
        const End& b = face_ends[j];
        const TPoint2D across = minus(b.at, a.at);
        const double d = norm(across);
        if (j == i || d > best_d || d <= eps_ || dot(a.dir, b.dir) < kAimCosine ||
            std::abs(dot(unit(across), a.dir)) > kCutSine)
          continue;
        best_d = d;
        best = j;
      }
      // Each pair once, from its first end, and only when the choice is mutual.
      if (!best || *best < i)
        continue;
      const End& b = face_ends[*best];
      End e{midpoint(a.at, b.at),
            unit({a.dir.x + b.dir.x, a.dir.y + b.dir.y}),
            best_d / 2,
            0,
            {a.own.front(), b.own.front()},
            TSegment2D{a.at, b.at},
            TSegment2D{a.at, b.at}};
      out.push_back(std::move(e));
    }
  }

  // A jamb: a short line joining the ends of two parallel faces, square to them, with nothing
  // else meeting its corners. One face at least is longer than it, so that a short wall piece is
  // not taken for one wide end; the other may turn a corner sooner (an entrance's jamb beside the
  // corner of a porch, whose outer face runs on for 10 cm only).
  void add_capped_ends(std::vector<End>& out) const {
    for (std::size_t k = 0; k < grid_.segments().size(); ++k) {
      const TSegment2D& cap = grid_.segments()[k];
      const double width = cap.length();
      const double widest = segment_pier_[k] ? o_.max_pier_thickness : o_.max_wall_thickness;
      if (segment_centre_[k] || width > widest || width <= eps_)
        continue;
      const auto f1 = only_other(cap.point1, k), f2 = only_other(cap.point2, k);
      if (!f1 || !f2 || *f1 == *f2)
        continue;
      const TSegment2D& s1 = grid_.segments()[*f1];
      const TSegment2D& s2 = grid_.segments()[*f2];
      if (std::max(s1.length(), s2.length()) <= width)
        continue;
      const TPoint2D u1 = unit(minus(cap.point1, far_end(s1, cap.point1)));
      const TPoint2D u2 = unit(minus(cap.point2, far_end(s2, cap.point2)));
      const TPoint2D along_cap = unit(minus(cap.point2, cap.point1));
      if (dot(u1, u2) < kAimCosine || std::abs(dot(u1, along_cap)) > kSquareSine)
        continue;
      if (!free_at(cap.point1, {k, *f1, *f2}) || !free_at(cap.point2, {k, *f1, *f2}))
        continue;
      out.push_back({midpoint(cap.point1, cap.point2),
                     unit({u1.x + u2.x, u1.y + u2.y}),
                     width / 2,
                     0,
                     {k, *f1, *f2},
                     {},
                     cap});
    }
  }

  // The one segment other than k that ends at p, if exactly one does.
  std::optional<std::size_t> only_other(const TPoint2D& p, std::size_t k) const {
    const auto it = incident_.find({p.x, p.y});
    if (it == incident_.end())
      return std::nullopt;
    std::optional<std::size_t> other;
    for (std::size_t s : it->second) {
      if (s == k)
        continue;
      if (other)
        return std::nullopt;
      other = s;
    }
    return other;
  }

  static TPoint2D far_end(const TSegment2D& s, const TPoint2D& near) {
    return s.point1 == near ? s.point2 : s.point1;
  }

  const DxfOptions& o_;
  double eps_;
  std::vector<const Path*> paths_;
  std::vector<bool> centre_;          // by path
  std::vector<bool> segment_centre_;  // by segment
  std::vector<bool> segment_pier_;    // by segment: of a pier's outline
  std::map<std::size_t, std::vector<std::size_t>> path_segments_;
  std::map<std::pair<double, double>, std::vector<std::size_t>> incident_;
  SegmentGrid grid_;
};

// Clear width between two ends that point at each other, if they do.
std::optional<double> facing_width(const End& a, const End& b) {
  const TPoint2D v = minus(b.at, a.at);
  const double d = norm(v);
  if (d <= 0)
    return std::nullopt;
  const TPoint2D w{v.x / d, v.y / d};
  if (dot(a.dir, w) < kFacingCosine || dot(b.dir, w) > -kFacingCosine)
    return std::nullopt;
  return d - a.reach - b.reach;
}

// The door of the drawing whose middle lies in the opening between a and b, if one does.
std::optional<TSegment2D> door_across(const End& a, const End& b, const std::vector<Door>& doors,
                                      double tol) {
  const TPoint2D u = unit(minus(b.at, a.at));
  const double len = norm(minus(b.at, a.at));
  const double band = std::max(a.half_width, b.half_width) + tol;
  const auto it = std::find_if(doors.begin(), doors.end(), [&](const Door& d) {
    const TPoint2D rel = minus(midpoint(d.opening.point1, d.opening.point2), a.at);
    const double along = dot(rel, u);
    return along >= -tol && along <= len + tol && std::abs(cross(u, rel)) <= band;
  });
  return it == doors.end() ? std::nullopt : std::optional<TSegment2D>(it->opening);
}

// The ends whose partner has them for its partner too: the gaps.
std::vector<bool> paired(const std::vector<std::optional<std::size_t>>& partner) {
  std::vector<bool> out(partner.size());
  for (std::size_t i = 0; i < partner.size(); ++i)
    out[i] = partner[i] && partner[*partner[i]] == i;
  return out;
}

// Each end's nearest unobstructed partner whose clear width lies within [lo, hi], among the
// ends not yet paired; `by_x` holds the ends sorted by x, so that the partners of one are
// searched only within the widest gap's reach.
void pair_ends(const GapFinder& finder, const std::vector<End>& ends,
               const std::vector<std::size_t>& by_x, double lo, double hi,
               std::vector<std::optional<std::size_t>>& partner) {
  double max_reach = 0;
  for (const End& e : ends)
    max_reach = std::max(max_reach, e.reach);
  const double span = hi + 2 * max_reach;
  const std::vector<bool> taken = paired(partner);
  std::vector<std::optional<std::size_t>> found(ends.size());
  for (std::size_t r = 0; r < by_x.size(); ++r) {
    const std::size_t i = by_x[r];
    if (taken[i])
      continue;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < by_x.size(); ++q) {
      const std::size_t j = by_x[q];
      if (ends[j].at.x < ends[i].at.x - span || taken[j])
        continue;
      if (ends[j].at.x > ends[i].at.x + span)
        break;
      const auto width = j == i ? std::nullopt : facing_width(ends[i], ends[j]);
      if (!width || *width < lo || *width > hi)
        continue;
      const double d = norm(minus(ends[j].at, ends[i].at));
      if (d >= best || finder.obstructed(ends[i], ends[j]))
        continue;
      best = d;
      found[i] = j;
    }
  }
  for (std::size_t i = 0; i < ends.size(); ++i) {
    if (!taken[i])
      partner[i] = found[i];
  }
}

// One end for the ends drawn at one point, pointing one way: a wall two rooms' outlines both
// draw, cut by one doorway, stops twice at each jamb, and two partners at the same distance
// would leave neither end the other's nearest.
std::vector<End> merge_coincident(std::vector<End> ends, const DxfOptions& o) {
  const double eps = std::max(o.snap_tolerance, 1e-6) * 1.01;
  std::sort(ends.begin(), ends.end(), [](const End& a, const End& b) {
    return a.at.x != b.at.x ? a.at.x < b.at.x : a.at.y < b.at.y;
  });
  std::vector<End> out;
  std::vector<bool> merged(ends.size(), false);
  for (std::size_t i = 0; i < ends.size(); ++i) {
    if (merged[i])
      continue;
    End e = ends[i];
    for (std::size_t j = i + 1; j < ends.size() && ends[j].at.x <= e.at.x + eps; ++j) {
      if (merged[j] || norm(minus(ends[j].at, e.at)) > eps || dot(ends[j].dir, e.dir) < kAimCosine)
        continue;
      merged[j] = true;
      e.own.insert(e.own.end(), ends[j].own.begin(), ends[j].own.end());
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

WallOpenings find_wall_gaps(const std::vector<Path>& faces, const std::vector<Path>& centre_lines,
                            const std::vector<Door>& doors, const DxfOptions& options,
                            const std::vector<bool>& piers) {
  GapFinder finder(faces, centre_lines, options, piers);
  const std::vector<End> ends = merge_coincident(finder.ends(), options);
  std::vector<std::size_t> by_x(ends.size());
  for (std::size_t i = 0; i < ends.size(); ++i)
    by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t a, std::size_t b) { return ends[a].at.x < ends[b].at.x; });

  std::vector<std::optional<std::size_t>> partner(ends.size());
  pair_ends(finder, ends, by_x, options.door_min_width, options.door_max_width, partner);
  const std::vector<bool> doorway = paired(partner);
  if (options.max_opening_width > options.door_max_width) {
    pair_ends(finder, ends, by_x, std::nextafter(options.door_max_width, HUGE_VAL),
              options.max_opening_width, partner);
  }

  WallOpenings out;
  const double tol = std::max(options.snap_tolerance, 0.01);
  const std::vector<bool> gap = paired(partner);
  for (std::size_t i = 0; i < ends.size(); ++i) {
    if (!gap[i] && ends[i].cap)
      out.loose_caps.push_back(*ends[i].cap);
    if (!gap[i] || *partner[i] < i)
      continue;
    const End& a = ends[i];
    const End& b = ends[*partner[i]];
    WallGap g;
    g.across = {a.at, b.at};
    for (const End* e : {&a, &b}) {
      if (e->cap)
        g.caps.push_back(*e->cap);
    }
    g.jambs = {a.jamb, b.jamb};
    g.door = {{a.at, b.at}, false, true, !doorway[i]};
    g.drawn_door = door_across(a, b, doors, tol);
    out.gaps.push_back(std::move(g));
  }
  return out;
}

}  // namespace hycar::maps
