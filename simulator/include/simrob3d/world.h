#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <memory>
#include <string>
#include <vector>

#include "simrob3d/kinematics.h"
#include "simrob3d/ring.h"

class b2World;
class b2Body;

namespace simrob3d {

class TriangleBvh;

enum class ObstacleShape { Box, Circle };

// An obstacle the robot's map may not contain. It moves along `waypoints` (world frame, m) at
// `speed` (m/s), back to the first after the last when `cyclic`, else it stops there.
struct ObstacleSpec {
  std::string name;
  ObstacleShape shape = ObstacleShape::Box;
  double x = 0, y = 0, theta = 0;
  double length = 0.1, width = 0.1;  // box
  double radius = 0.05;              // circle
  std::vector<mrpt::math::TPoint2D> waypoints = {};
  double speed = 0;
  bool cyclic = true;
  bool present = true;  // absent obstacles neither move nor collide nor reflect until they appear
};

// A change at a given time, so that "moving an obstacle during the run" is reproducible.
enum class EventAction { Appear, Disappear, MoveTo };

struct ObstacleEvent {
  double time = 0;
  std::string obstacle;
  EventAction action = EventAction::Appear;
  double x = 0, y = 0;
};

// Who drove into whom at a contact: the robot, when the other body stood still, or when the
// robot's own velocity at the contact point closed the gap at least as fast as the other's;
// otherwise the other body (a moving obstacle, or another robot) drove into, or brushed, a robot
// that was standing, creeping, sliding past or moving away.
enum class ContactCause { Robot, Other };

struct Collision {
  double time = 0;
  std::size_t robot = 0;
  mrpt::math::TPoint2D where;
  std::string with;  // "wall", the obstacle's name, or "robot N"
  // Closing speeds at the contact point along the contact normal, m/s: the robot's towards the
  // other body, and the other body's towards the robot (0 for a wall).
  double robot_closing = 0;
  double other_closing = 0;
  ContactCause cause = ContactCause::Robot;
};

// Closing speeds below this, m/s, are resting contact, not driving into something.
inline constexpr double kClosingSpeedEpsilon = 1e-3;

const char* to_string(ContactCause cause);

// The SimRob3D world on Box2D: static walls, robots, obstacles. It owns ground truth.
// Box2D works in units of 10 cm here: its fixed contact skin (0.5 cm per unit) would otherwise
// be a large share of a 6 x 8 cm robot.
class World {
 public:
  World();
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // One group of closed outlines, nested as a cut through solids nests them: a point inside an
  // odd number of a group's outlines is inside that group's solid. Several groups (the cuts of
  // a 3-D model at several heights) make the union of their solids.
  void add_walls(const std::vector<Ring>& rings);
  // Where the world ends, when no outline encloses it (a model of separate wall pieces): poses
  // outside are refused.
  void set_bounds(const mrpt::math::TPoint2D& lo, const mrpt::math::TPoint2D& hi);
  void add_obstacle(const ObstacleSpec& spec);
  void schedule(const ObstacleEvent& event);
  // Adds a robot and returns its index (0 for the first). Throws hycar::InputError (section
  // "robot") when the footprint overlaps walls, obstacles or another robot.
  std::size_t place_robot(double length, double width, const mrpt::math::TPose2D& pose);

  // Why a robot of this footprint cannot stand at `pose` (outside the world, or overlapping a
  // wall, an obstacle or a robot other than `skip`), or "" when it can.
  std::string footprint_problem(double length, double width, const mrpt::math::TPose2D& pose,
                                std::size_t skip) const;
  // Carries a robot to `pose` at rest, as a hand lifting it would: no contact on the way.
  void move_robot(std::size_t robot, const mrpt::math::TPose2D& pose);

  // Drives each robot by its motion (robot frame) over dt, moves obstacles, applies due events.
  void step(const std::vector<Motion>& motions, double dt);
  void step(const Motion& motion, double dt) { step(std::vector<Motion>{motion}, dt); }

  double time() const { return time_; }
  mrpt::math::TPose2D robot_pose(std::size_t robot = 0) const;
  std::size_t robot_count() const;
  mrpt::math::TPoint2D obstacle_position(std::size_t i) const;
  const std::vector<ObstacleSpec>& obstacles() const { return obstacle_specs_; }
  bool obstacle_present(std::size_t i) const;
  const std::vector<Collision>& collisions() const { return collisions_; }
  const std::vector<Ring>& walls() const { return walls_; }

  // Nearest echo inside a cone (apex `from`, axis `heading`, full width `aperture`) up to
  // max_range: exact against every wall edge, obstacle and other robot (robot `self` does not
  // see its own body). Returns max_range when nothing is that close. aperture 0 is a beam.
  double nearest_in_cone(const mrpt::math::TPoint2D& from, double heading, double aperture,
                         double max_range, std::size_t self = 0) const;
  bool inside_walls_or_obstacles(const mrpt::math::TPoint2D& p) const;

  // 3-D sensing, in a world built from a 3-D model (a blueprint's walls stand to any height and
  // need none of it). The walls are then what the body meets; a sensor sees instead the model's
  // cut at its own mount height (one plane per height, added before the run), and, off that
  // plane, the model's surface, whose heights count from `floor`.
  void add_sensing_plane(double height, const std::vector<Ring>& rings);
  void set_surface(std::shared_ptr<const TriangleBvh> surface, double floor);
  bool has_surface() const;
  // The nearest echo for a sensor `height` above the floor, in a cone `aperture` across and
  // `vertical_aperture` high (full widths; 0 high: the plane alone): nearest_in_cone against its
  // plane, each surface triangle's nearest point when the cone holds it, and rays along the
  // cone's boundary about every 7.5 degrees. Without a surface, exactly nearest_in_cone.
  double nearest_in_3d_cone(const mrpt::math::TPoint2D& from, double height, double heading,
                            double aperture, double vertical_aperture, double max_range,
                            std::size_t self = 0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Ring> walls_;
  std::vector<std::vector<std::size_t>> wall_groups_;  // each add_walls group's outlines
  Ring bounds_;
  std::vector<ObstacleSpec> obstacle_specs_;
  std::vector<ObstacleEvent> events_;
  std::vector<Collision> collisions_;
  double time_ = 0;
};

}  // namespace simrob3d
