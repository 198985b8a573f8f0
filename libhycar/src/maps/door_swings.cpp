#include "door_swings.h"

#include <mrpt/core/bits_math.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "hycar/maps/plane_vector.h"

namespace hycar::maps {
namespace {

using mrpt::math::TPoint2D;

double squared(double v) {
  return v * v;
}

double dist2(const TPoint2D& a, const TPoint2D& b) {
  return squared(a.x - b.x) + squared(a.y - b.y);
}

// The wall-layer line from a swing's hinge out to the open end of its arc: the leaf of a door
// drawn ajar. Hand drawings leave it well off the arc (hal9k's leaves stop up to 11 cm from the
// arc's end on a 1 m door, a few degrees short of it), so it needs only to start within a tenth
// of the radius of the hinge, be as long as the radius to within 15 %, and point nearer the arc's
// end `tip` than its other end. Returns the line's index.
std::optional<std::size_t> leaf_of(const DoorSwing& s, const TPoint2D& tip, const TPoint2D& other,
                                   const std::vector<Path>& walls, std::size_t arc, double tol) {
  const double near2 = squared(std::max(tol, 0.1 * s.radius));
  auto angle_to = [&](const TPoint2D& from, const TPoint2D& a, const TPoint2D& b) {
    return std::abs(std::remainder(
        std::atan2(b.y - from.y, b.x - from.x) - std::atan2(a.y - from.y, a.x - from.x), 2 * M_PI));
  };
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Path& p = walls[i];
    if (i == arc || p.closed || p.points.size() != 2)
      continue;
    for (int end = 0; end < 2; ++end) {
      const TPoint2D& root = end == 0 ? p.points.front() : p.points.back();
      const TPoint2D& out = end == 0 ? p.points.back() : p.points.front();
      const double len = std::sqrt(dist2(root, out));
      if (dist2(root, s.hinge) > near2 || std::abs(len - s.radius) > 0.15 * s.radius)
        continue;
      if (angle_to(s.hinge, out, tip) < angle_to(s.hinge, out, other) &&
          angle_to(s.hinge, out, tip) < mrpt::DEG2RAD(15.0))
        return i;
    }
  }
  return std::nullopt;
}

// Whether one straight piece of a wall path other than `arc` passes within `near` of both p and q.
bool on_one_wall_line(const TPoint2D& p, const TPoint2D& q, const std::vector<Path>& walls,
                      std::size_t arc, double near) {
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (i == arc)
      continue;
    for (const auto& s : walls[i].segments()) {
      if (s.length() > 2 * near && plane::distance_to_segment(p, s.point1, s.point2) <= near &&
          plane::distance_to_segment(q, s.point1, s.point2) <= near)
        return true;
    }
  }
  return false;
}

// A two-point wall line other than `arc` with an end within `near` of p.
std::optional<std::size_t> line_ending_at(const TPoint2D& p, const std::vector<Path>& walls,
                                          std::size_t arc, double near) {
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Path& w = walls[i];
    if (i != arc && !w.closed && w.points.size() == 2 &&
        (dist2(w.points.front(), p) <= near * near || dist2(w.points.back(), p) <= near * near))
      return i;
  }
  return std::nullopt;
}

}  // namespace

// A swing arc runs from the open leaf to the closed position on the far jamb. The leaf is the
// wall-layer line from the hinge to one arc end: that line is removed (an open door is not a
// wall) and the opening is the chord from the hinge to the other end.
void resolve_swings(const std::vector<DoorSwing>& swings, DxfDrawing& d, double tol) {
  const double tol2 = tol * tol;
  for (const auto& s : swings) {
    const TPoint2D* closed_end = nullptr;
    for (int which = 0; which < 2 && !closed_end; ++which) {
      const TPoint2D& leaf_tip = which == 0 ? s.end0 : s.end1;
      auto it = std::find_if(d.walls.begin(), d.walls.end(), [&](const Path& p) {
        if (p.points.size() != 2 || p.closed)
          return false;
        const auto& a = p.points.front();
        const auto& b = p.points.back();
        return (dist2(a, s.hinge) <= tol2 && dist2(b, leaf_tip) <= tol2) ||
               (dist2(b, s.hinge) <= tol2 && dist2(a, leaf_tip) <= tol2);
      });
      if (it != d.walls.end()) {
        d.walls.erase(it);
        closed_end = which == 0 ? &s.end1 : &s.end0;
        continue;
      }
      // Drawn on a door layer, the leaf came out as a door line; it is no doorway either.
      auto leaf = std::find_if(d.doors.begin(), d.doors.end(), [&](const Door& door) {
        const auto& a = door.opening.point1;
        const auto& b = door.opening.point2;
        return !door.from_swing_arc && ((dist2(a, s.hinge) <= tol2 && dist2(b, leaf_tip) <= tol2) ||
                                        (dist2(b, s.hinge) <= tol2 && dist2(a, leaf_tip) <= tol2));
      });
      if (leaf != d.doors.end()) {
        d.doors.erase(leaf);
        closed_end = which == 0 ? &s.end1 : &s.end0;
      }
    }
    if (!closed_end) {
      // No leaf drawn: the closed position meets the far jamb, where a wall line ends; the open
      // end hangs in the room.
      auto nearest_wall_end = [&](const TPoint2D& q) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& p : d.walls) {
          best = std::min({best, dist2(p.points.front(), q), dist2(p.points.back(), q)});
        }
        return best;
      };
      closed_end = nearest_wall_end(s.end0) <= nearest_wall_end(s.end1) ? &s.end0 : &s.end1;
    }
    d.doors.push_back({{s.hinge, *closed_end}, true, false});
  }
}

// A door drawn ajar: an arc of door radius that is not a quarter circle, with its leaf drawn
// from the hinge to one end. The arc and the leaf are no walls; the doorway runs from the hinge
// to the arc's other end, the door's closed position.
void resolve_ajar_swings(const std::vector<AjarSwing>& ajar, DxfDrawing& d, double tol) {
  std::vector<bool> drop(d.walls.size(), false);
  for (const auto& [s, arc] : ajar) {
    bool found = false;
    for (int which = 0; which < 2 && !found; ++which) {
      const TPoint2D& tip = which == 0 ? s.end0 : s.end1;
      const TPoint2D& other = which == 0 ? s.end1 : s.end0;
      const auto leaf = leaf_of(s, tip, other, d.walls, arc, tol);
      if (!leaf || drop[*leaf])
        continue;
      drop[*leaf] = drop[arc] = true;
      d.doors.push_back({{s.hinge, other}, true, false});
      ++d.door_symbols.ajar_swings;
      found = true;
    }
    // No leaf from the hinge (hal9k's narrow door has its leaf drawn from 39 cm beside it): the
    // hinge and one end of the arc on one straight wall line still make a door closed along
    // that wall; a line ending at the arc's other end is then its leaf.
    for (int which = 0; which < 2 && !found; ++which) {
      const TPoint2D& closed = which == 0 ? s.end0 : s.end1;
      const TPoint2D& open = which == 0 ? s.end1 : s.end0;
      if (!on_one_wall_line(s.hinge, closed, d.walls, arc, std::max(tol, 0.1 * s.radius)))
        continue;
      drop[arc] = true;
      if (const auto leaf = line_ending_at(open, d.walls, arc, std::max(tol, 0.1 * s.radius)))
        drop[*leaf] = true;
      d.doors.push_back({{s.hinge, closed}, true, false});
      ++d.door_symbols.ajar_swings;
      found = true;
    }
  }
  std::size_t k = 0;
  d.walls.erase(
      std::remove_if(d.walls.begin(), d.walls.end(), [&](const Path&) { return drop[k++]; }),
      d.walls.end());
}

}  // namespace hycar::maps
