#include "simrob3d/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "hycar/core/input_error.h"
#include "hycar/maps/polygon_with_holes.h"
#include "simrob3d/triangle_bvh.h"

namespace simrob3d {
namespace {

using hycar::maps::ring_contains;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

constexpr double kUnitsPerMetre = 10.0;
constexpr double kPi = 3.14159265358979323846;

b2Vec2 to_b2(const TPoint2D& p) {
  return {static_cast<float>(p.x * kUnitsPerMetre), static_cast<float>(p.y * kUnitsPerMetre)};
}
TPoint2D from_b2(const b2Vec2& v) {
  return {v.x / kUnitsPerMetre, v.y / kUnitsPerMetre};
}

// What a fixture is, packed into Box2D's user data: wall edge i, the robot, or obstacle i.
enum class Kind : std::uintptr_t { Wall = 0, Robot = 1, Obstacle = 2 };
std::uintptr_t tag(Kind k, std::size_t index) {
  return (static_cast<std::uintptr_t>(index) << 2) | static_cast<std::uintptr_t>(k);
}
Kind kind_of(b2Fixture* f) {
  return static_cast<Kind>(f->GetUserData().pointer & 3u);
}
std::size_t index_of(b2Fixture* f) {
  return f->GetUserData().pointer >> 2;
}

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

const char* to_string(ContactCause cause) {
  return cause == ContactCause::Robot ? "robot" : "other";
}

struct World::Impl : public b2ContactListener {
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* walls = nullptr;
  std::vector<b2Body*> robots;
  std::vector<b2Body*> obstacles;
  std::vector<std::size_t> next_waypoint;
  std::vector<std::pair<TPoint2D, TPoint2D>> wall_edges;
  std::map<Ring, std::size_t> wall_outlines;  // each outline's index in walls_, from a 2nd group
  // A world from a 3-D model: its cut at each sensor's mount height, which the sensors at that
  // height see instead of the walls (which are what the body meets), each in a Box2D world of
  // its own that is never stepped, for its broad phase; and the model's surface, for the rays
  // that leave that plane.
  struct Plane {
    double height = 0;
    std::unique_ptr<b2World> world;
    std::vector<std::pair<TPoint2D, TPoint2D>> edges;
  };
  std::vector<Plane> planes;
  std::shared_ptr<const TriangleBvh> surface;
  double floor = 0;
  std::size_t next_event = 0;

  // The nearest echo in a 2-D cone: of the walls, or of `plane` instead when given, and of the
  // obstacles and the robots other than `self`.
  double nearest_in_plane(const TPoint2D& from, double heading, double aperture, double max_range,
                          std::size_t self, const Plane* plane) const;
  World* owner = nullptr;

  // Box2D calls this while stepping, before the solver: the bodies' velocities are the ones
  // the cycle set, so the closing speeds are those of the motion that made the contact.
  void BeginContact(b2Contact* contact) override {
    b2Fixture* a = contact->GetFixtureA();
    b2Fixture* b = contact->GetFixtureB();
    b2WorldManifold manifold;
    contact->GetWorldManifold(&manifold);
    b2Vec2 normal = manifold.normal;  // from A to B
    if (kind_of(b) == Kind::Robot) {
      std::swap(a, b);
      normal = -normal;
    }
    if (kind_of(a) != Kind::Robot)
      return;
    const int points = contact->GetManifold()->pointCount;
    b2Vec2 at = a->GetBody()->GetPosition();
    if (points > 0) {
      at = manifold.points[0];
      if (points > 1)
        at = 0.5f * (manifold.points[0] + manifold.points[1]);
    }
    Collision c = attributed(a, b, normal, at);
    if (kind_of(b) == Kind::Robot) {
      // Both robots collided; each gets its record.
      owner->collisions_.push_back(c);
      c = attributed(b, a, -normal, at);
    }
    owner->collisions_.push_back(c);
  }

  // The record of robot fixture `r` touching `other`, `normal` pointing from r to other.
  Collision attributed(b2Fixture* r, b2Fixture* other, const b2Vec2& normal,
                       const b2Vec2& at) const {
    Collision c;
    c.time = owner->time_;
    c.robot = index_of(r);
    c.where = from_b2(robots[c.robot]->GetPosition());
    switch (kind_of(other)) {
      case Kind::Wall:
        c.with = "wall";
        break;
      case Kind::Obstacle:
        c.with = owner->obstacle_specs_[index_of(other)].name;
        break;
      case Kind::Robot:
        c.with = "robot " + std::to_string(index_of(other));
        break;
    }
    c.robot_closing =
        b2Dot(r->GetBody()->GetLinearVelocityFromWorldPoint(at), normal) / kUnitsPerMetre;
    c.other_closing =
        -b2Dot(other->GetBody()->GetLinearVelocityFromWorldPoint(at), normal) / kUnitsPerMetre;
    // Only a body in motion can drive into the robot: touching a wall or a standing obstacle is
    // the robot's doing even when it grazes at no closing speed.
    const double other_speed = other->GetBody()->GetLinearVelocity().Length() / kUnitsPerMetre;
    c.cause = c.robot_closing > kClosingSpeedEpsilon || other_speed <= kClosingSpeedEpsilon
                  ? ContactCause::Robot
                  : ContactCause::Other;
    return c;
  }
};

World::World() : impl_(std::make_unique<Impl>()) {
  impl_->owner = this;
  impl_->world.SetContactListener(impl_.get());
  impl_->world.SetAllowSleeping(false);
  b2BodyDef def;
  def.type = b2_staticBody;
  impl_->walls = impl_->world.CreateBody(&def);
}

World::~World() = default;

namespace {

// Each ring's edges as two-sided Box2D edges on `body`, tagged with their index in `edges`.
void add_edges(b2Body* body, const Ring& ring, std::vector<std::pair<TPoint2D, TPoint2D>>& edges) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const TPoint2D& a = ring[i];
    const TPoint2D& b = ring[(i + 1) % ring.size()];
    if (std::hypot(b.x - a.x, b.y - a.y) < 1e-6)
      continue;
    b2EdgeShape edge;
    edge.SetTwoSided(to_b2(a), to_b2(b));
    b2FixtureDef fd;
    fd.shape = &edge;
    fd.userData.pointer = tag(Kind::Wall, edges.size());
    body->CreateFixture(&fd);
    edges.emplace_back(a, b);
  }
}

}  // namespace

void World::add_walls(const std::vector<Ring>& rings) {
  // The same outline in two groups (a wall cut at two heights) is one body to meet. Only a
  // second group needs the outlines looked up, so a blueprint's one group keeps no copy of them.
  const bool first = wall_groups_.empty();
  if (!first && impl_->wall_outlines.empty()) {
    for (std::size_t i = 0; i < walls_.size(); ++i)
      impl_->wall_outlines.emplace(walls_[i], i);
  }
  std::vector<std::size_t>& group = wall_groups_.emplace_back();
  for (const auto& ring : rings) {
    if (ring.size() < 2)
      continue;
    if (!first) {
      if (const auto known = impl_->wall_outlines.find(ring); known != impl_->wall_outlines.end()) {
        group.push_back(known->second);
        continue;
      }
      impl_->wall_outlines.emplace(ring, walls_.size());
    }
    group.push_back(walls_.size());
    walls_.push_back(ring);
    add_edges(impl_->walls, ring, impl_->wall_edges);
  }
}

void World::set_bounds(const TPoint2D& lo, const TPoint2D& hi) {
  bounds_ = Ring{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
}

void World::add_sensing_plane(double height, const std::vector<Ring>& rings) {
  Impl::Plane plane{
      .height = height, .world = std::make_unique<b2World>(b2Vec2(0, 0)), .edges = {}};
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* body = plane.world->CreateBody(&def);
  for (const auto& ring : rings) {
    if (ring.size() >= 2)
      add_edges(body, ring, plane.edges);
  }
  impl_->planes.push_back(std::move(plane));
}

void World::set_surface(std::shared_ptr<const TriangleBvh> surface, double floor) {
  impl_->surface = std::move(surface);
  impl_->floor = floor;
}

bool World::has_surface() const {
  return impl_->surface != nullptr;
}

void World::add_obstacle(const ObstacleSpec& spec) {
  b2BodyDef def;
  def.type = b2_kinematicBody;
  def.position = to_b2({spec.x, spec.y});
  def.angle = static_cast<float>(spec.theta);
  def.enabled = spec.present;
  b2Body* body = impl_->world.CreateBody(&def);
  b2PolygonShape box;
  b2CircleShape circle;
  b2FixtureDef fd;
  if (spec.shape == ObstacleShape::Circle) {
    circle.m_radius = static_cast<float>(spec.radius * kUnitsPerMetre);
    fd.shape = &circle;
  } else {
    box.SetAsBox(static_cast<float>(spec.length / 2 * kUnitsPerMetre),
                 static_cast<float>(spec.width / 2 * kUnitsPerMetre));
    fd.shape = &box;
  }
  fd.userData.pointer = tag(Kind::Obstacle, impl_->obstacles.size());
  body->CreateFixture(&fd);
  impl_->obstacles.push_back(body);
  impl_->next_waypoint.push_back(0);
  obstacle_specs_.push_back(spec);
}

void World::schedule(const ObstacleEvent& event) {
  events_.push_back(event);
  std::stable_sort(events_.begin() + static_cast<long>(impl_->next_event), events_.end(),
                   [](const ObstacleEvent& a, const ObstacleEvent& b) { return a.time < b.time; });
}

bool World::inside_walls_or_obstacles(const TPoint2D& p) const {
  // Inside an odd number of one group's outlines: inside that group's solid.
  for (const auto& group : wall_groups_) {
    int crossings = 0;
    for (const std::size_t i : group)
      crossings += ring_contains(walls_[i], p) ? 1 : 0;
    if (crossings % 2 == 1)
      return true;
  }
  for (std::size_t i = 0; i < impl_->obstacles.size(); ++i) {
    if (!obstacle_present(i))
      continue;
    for (b2Fixture* f = impl_->obstacles[i]->GetFixtureList(); f; f = f->GetNext()) {
      if (f->TestPoint(to_b2(p)))
        return true;
    }
  }
  return false;
}

std::string World::footprint_problem(double length, double width, const TPose2D& pose,
                                     std::size_t skip) const {
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  bool inside_any = !bounds_.empty() && ring_contains(bounds_, {pose.x, pose.y});
  for (const auto& ring : walls_)
    inside_any = inside_any || ring_contains(ring, {pose.x, pose.y});
  if (!inside_any)
    return "the robot's pose (" + std::to_string(pose.x) + ", " + std::to_string(pose.y) +
           ") is outside the world";
  for (double fx : {-0.5, 0.0, 0.5}) {
    for (double fy : {-0.5, 0.0, 0.5}) {
      const TPoint2D corner{pose.x + c * fx * length - s * fy * width,
                            pose.y + s * fx * length + c * fy * width};
      bool on_robot = false;
      for (std::size_t r = 0; r < impl_->robots.size(); ++r) {
        if (r == skip)
          continue;
        for (b2Fixture* f = impl_->robots[r]->GetFixtureList(); f; f = f->GetNext()) {
          on_robot = on_robot || f->TestPoint(to_b2(corner));
        }
      }
      if (on_robot || inside_walls_or_obstacles(corner)) {
        return "the robot's footprint at (" + std::to_string(pose.x) + ", " +
               std::to_string(pose.y) + ") overlaps a wall, an obstacle or another robot";
      }
    }
  }
  return "";
}

std::size_t World::place_robot(double length, double width, const TPose2D& pose) {
  const std::string problem = footprint_problem(length, width, pose, impl_->robots.size());
  if (!problem.empty())
    throw hycar::InputError({.section = "robot", .key = "start"}, problem);
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2({pose.x, pose.y});
  def.angle = static_cast<float>(pose.phi);
  def.fixedRotation = false;
  b2Body* body = impl_->world.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(length / 2 * kUnitsPerMetre),
               static_cast<float>(width / 2 * kUnitsPerMetre));
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = 1.0f;
  fd.friction = 0.0f;
  fd.userData.pointer = tag(Kind::Robot, impl_->robots.size());
  body->CreateFixture(&fd);
  impl_->robots.push_back(body);
  return impl_->robots.size() - 1;
}

void World::move_robot(std::size_t robot, const TPose2D& pose) {
  b2Body* body = impl_->robots.at(robot);
  body->SetTransform(to_b2({pose.x, pose.y}), static_cast<float>(pose.phi));
  body->SetLinearVelocity({0, 0});
  body->SetAngularVelocity(0);
}

TPose2D World::robot_pose(std::size_t robot) const {
  const b2Body* body = impl_->robots.at(robot);
  const b2Vec2 p = body->GetPosition();
  return {p.x / kUnitsPerMetre, p.y / kUnitsPerMetre, body->GetAngle()};
}

std::size_t World::robot_count() const {
  return impl_->robots.size();
}

TPoint2D World::obstacle_position(std::size_t i) const {
  return from_b2(impl_->obstacles[i]->GetPosition());
}

bool World::obstacle_present(std::size_t i) const {
  return impl_->obstacles[i]->IsEnabled();
}

void World::step(const std::vector<Motion>& motions, double dt) {
  while (impl_->next_event < events_.size() && events_[impl_->next_event].time <= time_) {
    const ObstacleEvent& e = events_[impl_->next_event++];
    for (std::size_t i = 0; i < obstacle_specs_.size(); ++i) {
      if (obstacle_specs_[i].name != e.obstacle)
        continue;
      b2Body* body = impl_->obstacles[i];
      switch (e.action) {
        case EventAction::Appear:
          body->SetEnabled(true);
          break;
        case EventAction::Disappear:
          body->SetEnabled(false);
          break;
        case EventAction::MoveTo:
          body->SetTransform(to_b2({e.x, e.y}), body->GetAngle());
          break;
      }
    }
  }
  for (std::size_t i = 0; i < impl_->obstacles.size(); ++i) {
    const ObstacleSpec& spec = obstacle_specs_[i];
    b2Body* body = impl_->obstacles[i];
    std::size_t& next = impl_->next_waypoint[i];
    if (spec.waypoints.empty() || spec.speed <= 0 || next >= spec.waypoints.size() ||
        !body->IsEnabled()) {
      body->SetLinearVelocity({0, 0});
      continue;
    }
    // Walk the path for this step's distance, turning at waypoints mid-step, so that a loop
    // takes exactly its length over speed.
    const TPoint2D at = from_b2(body->GetPosition());
    TPoint2D p = at;
    double left = spec.speed * dt;
    while (left > 0 && next < spec.waypoints.size()) {
      const TPoint2D to = spec.waypoints[next];
      const double dist = std::hypot(to.x - p.x, to.y - p.y);
      if (dist > left + 1e-9) {
        p = {p.x + (to.x - p.x) / dist * left, p.y + (to.y - p.y) / dist * left};
        break;
      }
      p = to;
      left -= dist;
      ++next;
      if (next == spec.waypoints.size() && spec.cyclic)
        next = 0;
    }
    body->SetLinearVelocity({static_cast<float>((p.x - at.x) / dt * kUnitsPerMetre),
                             static_cast<float>((p.y - at.y) / dt * kUnitsPerMetre)});
  }
  for (std::size_t r = 0; r < impl_->robots.size(); ++r) {
    const Motion motion = r < motions.size() ? motions[r] : Motion{};
    const TPose2D p = robot_pose(r);
    const double c = std::cos(p.phi), s = std::sin(p.phi);
    const double wx = c * motion.dx - s * motion.dy, wy = s * motion.dx + c * motion.dy;
    impl_->robots[r]->SetLinearVelocity({static_cast<float>(wx / dt * kUnitsPerMetre),
                                         static_cast<float>(wy / dt * kUnitsPerMetre)});
    impl_->robots[r]->SetAngularVelocity(static_cast<float>(motion.dtheta / dt));
  }
  impl_->world.Step(static_cast<float>(dt), 8, 3);
  time_ += dt;
}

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
