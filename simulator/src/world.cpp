#include "simrob3d/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "hycar/core/input_error.h"
#include "hycar/maps/polygon_with_holes.h"
#include "simrob3d/triangle_bvh.h"
#include "world_impl.h"

namespace simrob3d {

using namespace world_detail;

const char* to_string(ContactCause cause) {
  return cause == ContactCause::Robot ? "robot" : "other";
}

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

}  // namespace simrob3d
