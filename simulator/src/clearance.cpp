#include "simrob3d/clearance.h"

#include <mrpt/math/TSegment2D.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace simrob3d {

using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

namespace {

std::array<TPoint2D, 4> rectangle(const TPoint2D& centre, double theta, double length,
                                  double width) {
  const double c = std::cos(theta), s = std::sin(theta), hl = length / 2, hw = width / 2;
  std::array<TPoint2D, 4> corners;
  const double sx[4] = {hl, -hl, -hl, hl}, sy[4] = {hw, hw, -hw, -hw};
  for (int i = 0; i < 4; ++i)
    corners[i] = {centre.x + c * sx[i] - s * sy[i], centre.y + s * sx[i] + c * sy[i]};
  return corners;
}

bool inside(const std::array<TPoint2D, 4>& poly, const TPoint2D& p) {
  bool in = false;
  for (std::size_t i = 0, j = 3; i < 4; j = i++) {
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < poly[j].x + (poly[i].x - poly[j].x) * (p.y - poly[j].y) / (poly[i].y - poly[j].y))
      in = !in;
  }
  return in;
}

// Distance between two segments that do not cross: the nearest of their end points to the other.
double segments(const TSegment2D& a, const TSegment2D& b) {
  return std::min(
      {a.distance(b.point1), a.distance(b.point2), b.distance(a.point1), b.distance(a.point2)});
}

double polygon_to_footprint(const std::vector<TPoint2D>& ring, bool closed,
                            const std::array<TPoint2D, 4>& footprint) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t edges = closed ? ring.size() : ring.size() - 1;
  for (std::size_t i = 0; i < edges && ring.size() >= 2; ++i) {
    const TSegment2D wall(ring[i], ring[(i + 1) % ring.size()]);
    if (inside(footprint, wall.point1))
      return 0;
    for (std::size_t k = 0; k < 4; ++k)
      best = std::min(best, segments(wall, TSegment2D(footprint[k], footprint[(k + 1) % 4])));
  }
  return best;
}

}  // namespace

double footprint_clearance(const World& world, const mrpt::math::TPose2D& pose, double length,
                           double width) {
  const auto footprint = rectangle({pose.x, pose.y}, pose.phi, length, width);
  double best = std::numeric_limits<double>::infinity();
  for (const Ring& ring : world.walls())
    best = std::min(best, polygon_to_footprint(ring, true, footprint));
  for (std::size_t i = 0; i < world.obstacles().size(); ++i) {
    if (!world.obstacle_present(i))
      continue;
    const ObstacleSpec& o = world.obstacles()[i];
    const TPoint2D at = world.obstacle_position(i);
    if (o.shape == ObstacleShape::Circle) {
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < 4; ++k)
        d = std::min(d, TSegment2D(footprint[k], footprint[(k + 1) % 4]).distance(at));
      best = std::min(best, inside(footprint, at) ? 0.0 : std::max(0.0, d - o.radius));
      continue;
    }
    const auto box = rectangle(at, o.theta, o.length, o.width);
    best = std::min(best, polygon_to_footprint({box.begin(), box.end()}, true, footprint));
  }
  return std::max(0.0, best);
}

}  // namespace simrob3d
