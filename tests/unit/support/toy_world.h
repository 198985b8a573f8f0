#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "hycar/core/command.h"
#include "hycar/core/robot_model.h"
#include "hycar/core/sensor_frame.h"

namespace hycar::test {

using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

struct Segment {
  TPoint2D a, b;
};

// A flat world of wall segments for the vital layer's closed-loop tests: exact geometry, no
// noise, so that a run is the same every time and a failure is the behaviour's.
class ToyWorld {
 public:
  void add_wall(const TPoint2D& a, const TPoint2D& b) { walls_.push_back({a, b}); }
  void add_box(double x0, double y0, double x1, double y1) {
    add_wall({x0, y0}, {x1, y0});
    add_wall({x1, y0}, {x1, y1});
    add_wall({x1, y1}, {x0, y1});
    add_wall({x0, y1}, {x0, y0});
  }
  const std::vector<Segment>& walls() const { return walls_; }

  // Distance from p along `angle` to the nearest wall, infinity when the ray meets none.
  double cast(const TPoint2D& p, double angle) const {
    const double dx = std::cos(angle), dy = std::sin(angle);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Segment& w : walls_) {
      const double ex = w.b.x - w.a.x, ey = w.b.y - w.a.y;
      const double denom = dx * ey - dy * ex;
      if (std::abs(denom) < 1e-12)
        continue;  // parallel
      const double qx = w.a.x - p.x, qy = w.a.y - p.y;
      const double t = (qx * ey - qy * ex) / denom;  // along the ray
      const double u = (qx * dy - qy * dx) / denom;  // along the wall
      if (t >= 0 && u >= 0 && u <= 1)
        nearest = std::min(nearest, t);
    }
    return nearest;
  }

 private:
  std::vector<Segment> walls_;
};

inline double cross(const TPoint2D& o, const TPoint2D& a, const TPoint2D& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

inline bool segments_cross(const Segment& s, const Segment& t) {
  const double d1 = cross(t.a, t.b, s.a), d2 = cross(t.a, t.b, s.b);
  const double d3 = cross(s.a, s.b, t.a), d4 = cross(s.a, s.b, t.b);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

inline double point_segment_distance(const TPoint2D& p, const Segment& s) {
  const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
  const double len2 = ex * ex + ey * ey;
  const double t =
      len2 > 0 ? std::clamp(((p.x - s.a.x) * ex + (p.y - s.a.y) * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (s.a.x + t * ex), p.y - (s.a.y + t * ey));
}

inline double segment_distance(const Segment& s, const Segment& t) {
  if (segments_cross(s, t))
    return 0;
  return std::min({point_segment_distance(s.a, t), point_segment_distance(s.b, t),
                   point_segment_distance(t.a, s), point_segment_distance(t.b, s)});
}

// The footprint's outline at a pose, corner to corner.
inline std::array<Segment, 4> footprint(const RobotModel& robot, const TPose2D& pose) {
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const auto corner = [&](double x, double y) {
    return TPoint2D{pose.x + c * x - s * y, pose.y + s * x + c * y};
  };
  const double hl = robot.length / 2, hw = robot.width / 2;
  const TPoint2D fl = corner(hl, hw), fr = corner(hl, -hw), rl = corner(-hl, hw),
                 rr = corner(-hl, -hw);
  return {Segment{fl, fr}, Segment{fr, rr}, Segment{rr, rl}, Segment{rl, fl}};
}

// Distance from the footprint's outline to the nearest wall (0 once they touch). A wall wholly
// inside the footprint cannot happen in a run that starts clear and never touches.
inline double clearance(const ToyWorld& world, const RobotModel& robot, const TPose2D& pose) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Segment& edge : footprint(robot, pose)) {
    for (const Segment& w : world.walls())
      nearest = std::min(nearest, segment_distance(edge, w));
  }
  return nearest;
}

// What the robot's sonars read at a pose: each cone's echo is the nearest wall along `rays`
// rays spread evenly across it, read no closer than the sensor's min range and clipped to its
// max range (which also stands for no echo).
inline std::vector<RangeReading> sonar_readings(const ToyWorld& world, const RobotModel& robot,
                                                const TPose2D& pose, int rays = 5) {
  std::vector<RangeReading> readings;
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  for (const SensorMount& m : robot.mounts) {
    const TPoint2D at{pose.x + c * m.x - s * m.y, pose.y + s * m.x + c * m.y};
    double range = std::numeric_limits<double>::infinity();
    for (int k = 0; k < rays; ++k) {
      const double offset = (static_cast<double>(k) / (rays - 1) - 0.5) * m.aperture;
      range = std::min(range, world.cast(at, pose.phi + m.theta + offset));
    }
    readings.push_back({m.sensor, m.beam, std::clamp(range, m.min_range, m.max_range)});
  }
  return readings;
}

// The robot's exact motion under a command for dt: a bicycle (Ackermann, turn = steering angle,
// heading rate v tan(turn) / wheelbase) or a unicycle (differential, turn = rate), speed and
// turn clipped to the robot's limits as the simulator's actuators are.
inline TPose2D drive(const RobotModel& robot, const TPose2D& p, const Command& command, double dt) {
  const double v = std::clamp(command.speed, -robot.max_speed, robot.max_speed);
  const double turn = std::clamp(command.turn, -robot.max_turn, robot.max_turn);
  const double rate = robot.drive == Drive::Ackermann ? v * std::tan(turn) / robot.wheelbase : turn;
  const double dphi = rate * dt;
  double dx = v * dt, dy = 0;
  if (std::abs(dphi) > 1e-9) {
    const double r = v / rate;
    dx = r * std::sin(dphi);
    dy = r * (1 - std::cos(dphi));
  }
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  return {p.x + c * dx - s * dy, p.y + s * dx + c * dy,
          std::remainder(p.phi + dphi, 2 * std::numbers::pi)};
}

// The motion from one pose to the next in the first pose's frame: what encoders report.
inline Odometry odometry_between(const TPose2D& from, const TPose2D& to) {
  const double c = std::cos(from.phi), s = std::sin(from.phi);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy,
          std::remainder(to.phi - from.phi, 2 * std::numbers::pi)};
}

// One robot in a toy world, cycle by cycle: sense() gives the frame at the current pose with
// the odometry of the last step, step() drives one cycle (robot.cycle_time) under a command. A
// footprint that touches a wall is recorded and reported as a bump; the robot is not stopped by
// it, the test judges. The world must outlive the robot.
class ToyRobot {
 public:
  ToyRobot(const ToyWorld& world, const RobotModel& robot, const TPose2D& start)
      : world_(world), robot_(robot), pose_(start), previous_(start) {
    min_clearance_ = clearance(world_, robot_, pose_);
  }

  SensorFrame sense() const {
    SensorFrame f;
    f.cycle = cycles_;
    f.time = cycles_ * robot_.cycle_time;
    f.odometry = odometry_between(previous_, pose_);
    f.readings = sonar_readings(world_, robot_, pose_);
    f.bumped = bumped_;
    return f;
  }

  void step(const Command& command) {
    previous_ = pose_;
    pose_ = drive(robot_, pose_, command, robot_.cycle_time);
    ++cycles_;
    const double gap = clearance(world_, robot_, pose_);
    bumped_ = gap <= 0;
    touched_ = touched_ || bumped_;
    min_clearance_ = std::min(min_clearance_, gap);
    last_distance_ = std::hypot(pose_.x - previous_.x, pose_.y - previous_.y);
  }

  const TPose2D& pose() const { return pose_; }
  int cycles() const { return cycles_; }
  bool touched() const { return touched_; }
  double min_clearance() const { return min_clearance_; }
  double last_distance() const { return last_distance_; }  // m driven in the last step

 private:
  const ToyWorld& world_;
  RobotModel robot_;
  TPose2D pose_, previous_;
  int cycles_ = 0;
  bool bumped_ = false, touched_ = false;
  double min_clearance_ = 0;
  double last_distance_ = 0;
};

}  // namespace hycar::test
