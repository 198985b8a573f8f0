// What the world's range sensors read: the nearest wall, obstacle or robot in a cone, in the
// plane of a DXF world or in a model's 3-D surface.
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "simrob3d/world.h"
#include "world_impl.h"

namespace simrob3d {
namespace {

double cross(double ax, double ay, double bx, double by) {
  return ax * by - ay * bx;
}

// Distance from o to the nearest point of segment ab that lies in the cone between the unit
// directions r (right edge) and l (left edge); infinity when none does. For a beam r == l.
double segment_in_cone(const TPoint2D& o, const TPoint2D& r, const TPoint2D& l, bool beam,
                       const TPoint2D& a, const TPoint2D& b) {
  const double ax = a.x - o.x, ay = a.y - o.y, bx = b.x - o.x, by = b.y - o.y;
  const double dx = bx - ax, dy = by - ay;
  if (beam) {
    // Ray o + s r against the segment.
    const double denom = cross(r.x, r.y, dx, dy);
    if (std::abs(denom) < 1e-15)
      return std::numeric_limits<double>::infinity();
    const double s = cross(ax, ay, dx, dy) / denom;
    const double t = cross(ax, ay, r.x, r.y) / denom;
    return (s >= 0 && t >= 0 && t <= 1) ? s : std::numeric_limits<double>::infinity();
  }
  // Clip the segment to the two half-planes that bound the cone (Cyrus-Beck).
  double t0 = 0, t1 = 1;
  auto clip = [&](double value_at_0, double slope) {  // keep value >= 0
    if (std::abs(slope) < 1e-18)
      return value_at_0 >= 0;
    const double t = -value_at_0 / slope;
    if (slope > 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    return t0 <= t1;
  };
  if (!clip(cross(r.x, r.y, ax, ay), cross(r.x, r.y, dx, dy))) {
    return std::numeric_limits<double>::infinity();
  }
  if (!clip(-cross(l.x, l.y, ax, ay), -cross(l.x, l.y, dx, dy))) {
    return std::numeric_limits<double>::infinity();
  }
  // Within the cone, but behind the apex only if the cone is wider than a half-plane, which
  // sensors are not; the nearest point of the clipped piece is the answer.
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? -(ax * dx + ay * dy) / len2 : 0.0;
  t = std::clamp(t, t0, t1);
  const double px = ax + t * dx, py = ay + t * dy;
  if (px * (r.x + l.x) + py * (r.y + l.y) < 0)
    return std::numeric_limits<double>::infinity();
  return std::hypot(px, py);
}

double circle_in_cone(const TPoint2D& o, const TPoint2D& r, const TPoint2D& l, bool beam,
                      const TPoint2D& c, double radius) {
  const double cx = c.x - o.x, cy = c.y - o.y;
  const double dist = std::hypot(cx, cy);
  if (dist <= radius)
    return 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  auto ray_hit = [&](const TPoint2D& d) {
    const double along = cx * d.x + cy * d.y;
    const double perp2 = dist * dist - along * along;
    if (along < 0 || perp2 > radius * radius)
      return inf;
    return along - std::sqrt(radius * radius - perp2);
  };
  if (beam)
    return ray_hit(r);
  const bool centre_inside = cross(r.x, r.y, cx, cy) >= 0 && cross(l.x, l.y, cx, cy) <= 0 &&
                             cx * (r.x + l.x) + cy * (r.y + l.y) >= 0;
  if (centre_inside)
    return dist - radius;
  return std::min(ray_hit(r), ray_hit(l));
}

}  // namespace

namespace {

// The cone's bounding box: apex, both edge ends, and the axis-aligned extremes it spans.
b2AABB cone_box(const TPoint2D& from, double heading, double aperture, double max_range) {
  double x0 = from.x, x1 = from.x, y0 = from.y, y1 = from.y;
  auto cover = [&](double angle) {
    const double px = from.x + max_range * std::cos(angle),
                 py = from.y + max_range * std::sin(angle);
    x0 = std::min(x0, px);
    x1 = std::max(x1, px);
    y0 = std::min(y0, py);
    y1 = std::max(y1, py);
  };
  cover(heading - aperture / 2);
  cover(heading + aperture / 2);
  for (int k = -4; k <= 4; ++k) {
    const double axis = k * kPi / 2;
    if (std::abs(std::remainder(axis - heading, 2 * kPi)) < aperture / 2)
      cover(axis);
  }
  b2AABB box;
  box.lowerBound = to_b2({x0, y0});
  box.upperBound = to_b2({x1, y1});
  return box;
}

std::vector<b2Fixture*> fixtures_in(const b2World& world, const b2AABB& box) {
  struct Query : b2QueryCallback {
    std::vector<b2Fixture*> found;
    bool ReportFixture(b2Fixture* f) override {
      found.push_back(f);
      return true;
    }
  } query;
  world.QueryAABB(&query, box);
  return std::move(query.found);
}

// The rays a sensor's cone sends along its boundary off its mount plane: about every 7.5
// degrees, and always at its corners.
constexpr double kRayStep = 7.5 * kPi / 180;

}  // namespace

double World::nearest_in_cone(const TPoint2D& from, double heading, double aperture,
                              double max_range, std::size_t self) const {
  return impl_->nearest_in_plane(from, heading, aperture, max_range, self, nullptr);
}

double World::Impl::nearest_in_plane(const TPoint2D& from, double heading, double aperture,
                                     double max_range, std::size_t self, const Plane* plane) const {
  const bool beam = aperture <= 0;
  const TPoint2D r{std::cos(heading - aperture / 2), std::sin(heading - aperture / 2)};
  const TPoint2D l{std::cos(heading + aperture / 2), std::sin(heading + aperture / 2)};
  const b2AABB box = cone_box(from, heading, aperture, max_range);

  double best = max_range;
  if (plane != nullptr) {
    for (b2Fixture* f : fixtures_in(*plane->world, box)) {
      const auto& [a, b] = plane->edges[index_of(f)];
      best = std::min(best, segment_in_cone(from, r, l, beam, a, b));
    }
  }
  for (b2Fixture* f : fixtures_in(world, box)) {
    double d = std::numeric_limits<double>::infinity();
    switch (kind_of(f)) {
      case Kind::Wall: {
        // With a model, the walls are the body's band; the sensors see their own plane.
        if (plane != nullptr)
          continue;
        const auto& [a, b] = wall_edges[index_of(f)];
        d = segment_in_cone(from, r, l, beam, a, b);
        break;
      }
      case Kind::Robot:
        // A robot's sensors do not see its own body; other robots are outlines like obstacles.
        if (index_of(f) == self)
          continue;
        [[fallthrough]];
      case Kind::Obstacle: {
        const b2Body* body = f->GetBody();
        if (!body->IsEnabled())
          continue;
        const b2Transform& xf = body->GetTransform();
        if (f->GetType() == b2Shape::e_circle) {
          const auto* c = static_cast<const b2CircleShape*>(f->GetShape());
          d = circle_in_cone(from, r, l, beam, from_b2(b2Mul(xf, c->m_p)),
                             c->m_radius / kUnitsPerMetre);
        } else {
          const auto* poly = static_cast<const b2PolygonShape*>(f->GetShape());
          for (int i = 0; i < poly->m_count; ++i) {
            const TPoint2D a = from_b2(b2Mul(xf, poly->m_vertices[i]));
            const TPoint2D b = from_b2(b2Mul(xf, poly->m_vertices[(i + 1) % poly->m_count]));
            d = std::min(d, segment_in_cone(from, r, l, beam, a, b));
          }
        }
        break;
      }
    }
    best = std::min(best, d);
  }
  return best;
}

double World::nearest_in_3d_cone(const TPoint2D& from, double height, double heading,
                                 double aperture, double vertical_aperture, double max_range,
                                 std::size_t self) const {
  if (!impl_->surface)
    return nearest_in_cone(from, heading, aperture, max_range, self);
  const Impl::Plane* plane = nullptr;
  for (const auto& p : impl_->planes) {
    if (p.height == height)
      plane = &p;
  }
  double best = impl_->nearest_in_plane(from, heading, aperture, max_range, self, plane);
  if (!(vertical_aperture > 0))
    return best;
  const int ups = std::max(1, static_cast<int>(std::ceil(vertical_aperture / 2 / kRayStep)));
  const int across =
      aperture > 0 ? std::max(2, 1 + static_cast<int>(std::ceil(aperture / kRayStep))) : 1;
  const mrpt::math::TPoint3D origin{from.x, from.y, impl_->floor + height};
  // Each triangle's own nearest point, when the cone holds it: exact for an edge or a face
  // facing the sensor, which the rays would find only between their elevations.
  const double rise = std::tan(vertical_aperture / 2);
  // A beam's azimuth holds no triangle's nearest point but by chance: rays only.
  if (aperture > 0) {
    const TPoint2D r{std::cos(heading - aperture / 2), std::sin(heading - aperture / 2)};
    const TPoint2D l{std::cos(heading + aperture / 2), std::sin(heading + aperture / 2)};
    auto inside = [&](const mrpt::math::TPoint3D& q) {
      const double dx = q.x - origin.x, dy = q.y - origin.y;
      return cross(r.x, r.y, dx, dy) >= 0 && cross(dx, dy, l.x, l.y) >= 0 &&
             dx * (r.x + l.x) + dy * (r.y + l.y) >= 0 &&
             std::abs(q.z - origin.z) <= rise * std::hypot(dx, dy);
    };
    // A box wholly beyond either side of the cone holds none of it: the largest value over the
    // box of the side's linear test, at the corner the test's signs pick.
    auto may_hold = [&](const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
      auto most = [&](double nx, double ny) {
        return (nx > 0 ? hi[0] : lo[0]) * nx + (ny > 0 ? hi[1] : lo[1]) * ny -
               (origin.x * nx + origin.y * ny);
      };
      return most(-r.y, r.x) >= 0 && most(l.y, -l.x) >= 0;
    };
    best = impl_->surface->nearest_point(origin, best, inside, may_hold);
  }
  // The rays along the cone's boundary: where the nearest point of a surface lies when the
  // cone does not hold the nearest point of any of its triangles (a table top above, whose
  // nearest point in the cone is where the upper edge meets it). Inside, the triangles' own
  // nearest points and the mount plane answer.
  auto cast = [&](double e, double phi) {
    const mrpt::math::TPoint3D dir{std::cos(e) * std::cos(phi), std::cos(e) * std::sin(phi),
                                   std::sin(e)};
    best = std::min(best, impl_->surface->ray(origin, dir, best));
  };
  const double top = vertical_aperture / 2;
  for (int j = 0; j < across; ++j) {
    const double phi = across == 1 ? heading : heading - aperture / 2 + aperture * j / (across - 1);
    cast(top, phi);
    cast(-top, phi);
  }
  if (across > 1) {
    for (int k = 1 - ups; k < ups; ++k) {
      if (k == 0)
        continue;  // in the mount plane
      cast(top * k / ups, heading - aperture / 2);
      cast(top * k / ups, heading + aperture / 2);
    }
  } else {
    for (int k = 1; k < ups; ++k) {
      cast(top * k / ups, heading);
      cast(-top * k / ups, heading);
    }
  }
  return best;
}

}  // namespace simrob3d
