#include "hycar/deliberative/place.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "hycar/config/nearest_name.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

using mrpt::math::TPoint2D;

namespace {

std::string text_of(const TPoint2D& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p.x, p.y);
  return buf;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos)
    return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A room cut into convex parts labels them "Room 3 #1", "Room 3 #2": the room is "Room 3".
std::string room_name(const std::string& label) {
  const auto hash = label.rfind(" #");
  return hash == std::string::npos ? label : label.substr(0, hash);
}

std::string nearest_suffix(const PlanningMap& map, const ObstacleOverlay* overlay,
                           const TPoint2D& p) {
  const auto n = nearest_passable(map, overlay, p);
  return n ? "; nearest free point " + text_of(*n) : "; the map has no free point";
}

}  // namespace

std::optional<TPoint2D> parse_point(const std::string& text) {
  std::string s = text;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  double x = 0, y = 0;
  if (!(in >> x >> y))
    return std::nullopt;
  std::string rest;
  if (in >> rest)
    return std::nullopt;
  if (!std::isfinite(x) || !std::isfinite(y))
    return std::nullopt;
  // Exactly one separator between the two numbers: "1,,2" is a typo, not a point.
  if (std::count(text.begin(), text.end(), ',') > 1)
    return std::nullopt;
  return TPoint2D{x, y};
}

std::optional<TPoint2D> nearest_passable(const PlanningMap& map, const ObstacleOverlay* overlay,
                                         const TPoint2D& p) {
  const maps::GridMap& g = map.grid();
  double best = std::numeric_limits<double>::infinity();
  std::optional<TPoint2D> out;
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      if (!map.passable(g.index(cx, cy), overlay))
        continue;
      const TPoint2D c = g.cell_center(cx, cy);
      const double d = std::hypot(c.x - p.x, c.y - p.y);
      if (d < best) {
        best = d;
        out = c;
      }
    }
  }
  return out;
}

TPoint2D check_place(const PlanningMap& map, const ObstacleOverlay* overlay, const TPoint2D& p,
                     const InputLocation& where, const std::string& what) {
  const maps::GridMap& g = map.grid();
  const std::int64_t c = map.cell_at(p);
  if (c < 0) {
    char extent[128];
    std::snprintf(extent, sizeof extent, "(x %.3f..%.3f m, y %.3f..%.3f m)", g.x_min(),
                  g.x_min() + g.width() * g.resolution(), g.y_min(),
                  g.y_min() + g.height() * g.resolution());
    throw InputError(where, what + " " + text_of(p) + " lies outside the map " + extent +
                                nearest_suffix(map, overlay, p));
  }
  const auto cell = static_cast<std::size_t>(c);
  if (map.passable(cell, overlay))
    return p;
  const int cx = static_cast<int>(cell % static_cast<std::size_t>(g.width()));
  const int cy = static_cast<int>(cell / static_cast<std::size_t>(g.width()));
  std::string problem;
  if (!g.is_free(cx, cy)) {
    problem = "is inside a wall or obstacle of the map";
  } else if (!g.is_cspace_free(cx, cy)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "is %.3f m from a wall, closer than the robot radius %.3f m",
                  map.wall_distance(cell), g.robot_radius());
    problem = buf;
  } else {
    problem = "is blocked by an obstacle the map does not show";
  }
  throw InputError(where,
                   what + " " + text_of(p) + " " + problem + nearest_suffix(map, overlay, p));
}

TPoint2D label_place(const PlanningMap& map, const ObstacleOverlay* overlay,
                     const std::string& label, const InputLocation& where) {
  const auto& regions = map.topology().regions();
  std::vector<int> members;
  // A part by its own label, else the whole room, else the same ignoring case.
  const auto collect = [&](auto&& same) {
    for (const auto& r : regions) {
      if (same(r.label))
        members.push_back(r.id);
    }
  };
  collect([&](const std::string& l) { return l == label; });
  if (members.empty())
    collect([&](const std::string& l) { return room_name(l) == label; });
  if (members.empty())
    collect([&](const std::string& l) { return lower(room_name(l)) == lower(label); });
  if (members.empty()) {
    std::vector<std::string> labels;
    for (const auto& r : regions) {
      if (std::find(labels.begin(), labels.end(), room_name(r.label)) == labels.end())
        labels.push_back(room_name(r.label));
    }
    const std::string near = config::nearest_name(label, labels);
    std::string hint;
    if (!near.empty()) {
      hint = "; did you mean '" + near + "'?";
    } else {
      hint = "; labels are";
      for (std::size_t i = 0; i < labels.size() && i < 12; ++i)
        hint += (i ? ", '" : " '") + labels[i] + "'";
      if (labels.size() > 12)
        hint += " and " + std::to_string(labels.size() - 12) + " more";
    }
    throw InputError(where, "no region is labelled '" + label + "'" + hint);
  }
  float best = -1;
  std::uint32_t best_cell = 0;
  for (int r : members) {
    for (std::uint32_t c : map.region_cells(r)) {
      if (!map.passable(c, overlay))
        continue;
      // Cells come in index order, so strict > keeps the lowest cell of a tie.
      const float d = map.wall_distance(c);
      if (d > best || (d == best && c < best_cell)) {
        best = d;
        best_cell = c;
      }
    }
  }
  if (best < 0)
    throw InputError(where, "region '" + label + "' has no point the robot fits in");
  return map.cell_centre(best_cell);
}

TPoint2D resolve_place(const PlanningMap& map, const ObstacleOverlay* overlay,
                       const std::string& text, const InputLocation& where,
                       const std::string& what) {
  const std::string t = trim(text);
  if (t.empty())
    throw InputError(where, what + " is empty; give X,Y in metres or a region label");
  if (const auto p = parse_point(t))
    return check_place(map, overlay, *p, where, what);
  const char first = t.front();
  if (std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' ||
      first == '.') {
    throw InputError(where, what + " '" + t + "' is not a point: expected X,Y in metres");
  }
  return label_place(map, overlay, t, where);
}

}  // namespace hycar::deliberative
