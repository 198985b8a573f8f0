#pragma once

// The world's Box2D side, shared by its bodies (world.cpp) and its sensing (world_sensing.cpp).
// Private to the simulator.

#include <box2d/box2d.h>

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "hycar/maps/polygon_with_holes.h"
#include "simrob3d/triangle_bvh.h"
#include "simrob3d/world.h"

namespace simrob3d {
namespace world_detail {

using hycar::maps::ring_contains;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

constexpr double kUnitsPerMetre = 10.0;
constexpr double kPi = 3.14159265358979323846;

inline b2Vec2 to_b2(const TPoint2D& p) {
  return {static_cast<float>(p.x * kUnitsPerMetre), static_cast<float>(p.y * kUnitsPerMetre)};
}
inline TPoint2D from_b2(const b2Vec2& v) {
  return {v.x / kUnitsPerMetre, v.y / kUnitsPerMetre};
}

// What a fixture is, packed into Box2D's user data: wall edge i, the robot, or obstacle i.
enum class Kind : std::uintptr_t { Wall = 0, Robot = 1, Obstacle = 2 };
inline std::uintptr_t tag(Kind k, std::size_t index) {
  return (static_cast<std::uintptr_t>(index) << 2) | static_cast<std::uintptr_t>(k);
}
inline Kind kind_of(b2Fixture* f) {
  return static_cast<Kind>(f->GetUserData().pointer & 3u);
}
inline std::size_t index_of(b2Fixture* f) {
  return f->GetUserData().pointer >> 2;
}

}  // namespace world_detail

using namespace world_detail;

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
    // the robot's doing even when it grazes at no closing speed. Against a moving body, the one
    // that closed the gap faster did it: a walker who runs into a robot creeping forward at a
    // few mm/s drove into it.
    const double other_speed = other->GetBody()->GetLinearVelocity().Length() / kUnitsPerMetre;
    const bool robot_closed =
        c.robot_closing > kClosingSpeedEpsilon && c.robot_closing >= c.other_closing;
    c.cause = robot_closed || other_speed <= kClosingSpeedEpsilon ? ContactCause::Robot
                                                                  : ContactCause::Other;
    return c;
  }
};

}  // namespace simrob3d
