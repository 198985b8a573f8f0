#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPolygon2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/math/TSegment2D.h>
#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "hycar/localizer/localizer.h"
#include "hycar/localizer/range_sensor_mount.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/grid_options.h"
#include "hycar/maps/polygon_map.h"

namespace hycar::test {

inline constexpr double kDeg = std::numbers::pi / 180;

// An L-shaped room with a square pillar in its upper arm, so that no rotation or reflection of
// the room maps it onto itself and global localization has a single answer. Every vertex lies on
// a multiple of 2 cm, so a grid of 1 or 2 cm cells is the exact map: whatever error a test sees
// comes from the localizer, not from rasterisation.
//
//   y 1.0 +----------+
//         |  []      |            [] pillar 0.30..0.40 x 0.70..0.80
//     0.5 |          +--------+
//         |                   |
//     0.0 +-------------------+
//         0         1.0      1.5  x
inline constexpr double kPillarX0 = 0.30, kPillarY0 = 0.70, kPillarX1 = 0.40, kPillarY1 = 0.80;

inline maps::PolygonMap l_room() {
  using mrpt::math::TPoint2D;
  using mrpt::math::TPolygon2D;
  maps::PolygonWithHoles p;
  p.outer = TPolygon2D(std::vector<TPoint2D>{
      {0.0, 0.0}, {1.5, 0.0}, {1.5, 0.5}, {1.0, 0.5}, {1.0, 1.0}, {0.0, 1.0}});
  // Holes run clockwise.
  p.holes.push_back(TPolygon2D(std::vector<TPoint2D>{{kPillarX0, kPillarY0},
                                                     {kPillarX0, kPillarY1},
                                                     {kPillarX1, kPillarY1},
                                                     {kPillarX1, kPillarY0}}));
  return maps::PolygonMap({p});
}

inline maps::GridMap grid_of(const maps::PolygonMap& map, double resolution = 0.02,
                             double robot_radius = 0.04) {
  maps::GridOptions o;
  o.resolution = resolution;
  o.robot_radius = robot_radius;
  o.margin = 2 * resolution;
  return maps::GridMap::rasterize(map, o);
}

// The paper's rig: `count` sonars evenly spaced on a ring of 3 cm around the centre, facing
// outwards, 30 degree cones reading 1 to 100 cm.
inline std::vector<localizer::RangeSensorMount> sonar_ring(int count = 16) {
  std::vector<localizer::RangeSensorMount> ring;
  for (int i = 0; i < count; ++i) {
    const double a = 2 * std::numbers::pi * i / count;
    ring.push_back({.id = i,
                    .x = 0.03 * std::cos(a),
                    .y = 0.03 * std::sin(a),
                    .theta = a,
                    .aperture = 30 * kDeg,
                    .min_range = 0.01,
                    .max_range = 1.0});
  }
  return ring;
}

// Pose `p` moved by `o` given in p's own frame, as odometry is.
inline mrpt::math::TPose2D compose(const mrpt::math::TPose2D& p, const localizer::Odometry& o) {
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  return {p.x + c * o.dx - s * o.dy, p.y + s * o.dx + c * o.dy,
          mrpt::math::wrapToPi(p.phi + o.dtheta)};
}

inline double distance_xy(const mrpt::math::TPose2D& a, const mrpt::math::TPose2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

inline double heading_error(const mrpt::math::TPose2D& a, const mrpt::math::TPose2D& b) {
  return std::abs(mrpt::math::wrapToPi(a.phi - b.phi));
}

// Odometry for a path of straight runs and turns on the spot: forward legs in `step` m pieces,
// turns in `turn_step` rad pieces, one update each.
struct Leg {
  double forward = 0;  // m
  double turn = 0;     // rad, counter-clockwise; a leg is one or the other
};

inline std::vector<localizer::Odometry> odometry_of(const std::vector<Leg>& legs,
                                                    double step = 0.02,
                                                    double turn_step = 10 * kDeg) {
  std::vector<localizer::Odometry> out;
  for (const Leg& leg : legs) {
    if (leg.forward != 0) {
      const int n = static_cast<int>(std::lround(std::abs(leg.forward) / step));
      for (int i = 0; i < n; ++i)
        out.push_back({leg.forward / n, 0, 0});
    }
    if (leg.turn != 0) {
      const int n = std::max(1, static_cast<int>(std::lround(std::abs(leg.turn) / turn_step)));
      for (int i = 0; i < n; ++i)
        out.push_back({0, 0, leg.turn / n});
    }
  }
  return out;
}

// Distance from (x, y) to the axis-aligned box [x0, x1] x [y0, y1], 0 inside it.
inline double distance_to_box(double x, double y, double x0, double y0, double x1, double y1) {
  const double dx = std::max({x0 - x, 0.0, x - x1});
  const double dy = std::max({y0 - y, 0.0, y - y1});
  return std::hypot(dx, dy);
}

// Ground truth for range readings: the nearest point of the room's edges (and of any unmapped
// box) inside each sonar's cone, by exact geometry rather than through the grid, so that the
// localizer meets the same discretisation error it would meet against a real robot.
class RangeSimulator {
 public:
  RangeSimulator(const maps::PolygonMap& map, std::vector<localizer::RangeSensorMount> mounts)
      : segments_(map.boundary_segments()), mounts_(std::move(mounts)) {}

  // An obstacle the localizer's map does not have.
  void add_box(double x0, double y0, double x1, double y1) {
    using mrpt::math::TPoint2D;
    const TPoint2D c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (int i = 0; i < 4; ++i)
      segments_.emplace_back(c[i], c[(i + 1) % 4]);
  }

  // Readings with Gaussian noise of sigma noise * range when noise > 0, clamped to the sensor's
  // limits.
  std::vector<localizer::RangeReading> read(const mrpt::math::TPose2D& robot, double noise = 0,
                                            std::mt19937* rng = nullptr) const {
    std::vector<localizer::RangeReading> out;
    const double c = std::cos(robot.phi), s = std::sin(robot.phi);
    for (const auto& m : mounts_) {
      const mrpt::math::TPoint2D at{robot.x + c * m.x - s * m.y, robot.y + s * m.x + c * m.y};
      double r = nearest_in_cone(at, robot.phi + m.theta, m.aperture, m.max_range);
      if (noise > 0 && rng != nullptr && r < m.max_range)
        r += std::normal_distribution<double>(0.0, noise * r)(*rng);
      out.push_back({m.id, std::clamp(r, m.min_range, m.max_range)});
    }
    return out;
  }

  // Clips each edge to the cone's two half-planes and takes its point nearest the apex.
  double nearest_in_cone(const mrpt::math::TPoint2D& o, double heading, double aperture,
                         double max_range) const {
    const auto cross = [](double ax, double ay, double bx, double by) { return ax * by - ay * bx; };
    const double e1x = std::cos(heading - aperture / 2), e1y = std::sin(heading - aperture / 2);
    const double e2x = std::cos(heading + aperture / 2), e2y = std::sin(heading + aperture / 2);
    double best = max_range;
    for (const auto& seg : segments_) {
      const double ax = seg.point1.x - o.x, ay = seg.point1.y - o.y;
      const double vx = seg.point2.x - seg.point1.x, vy = seg.point2.y - seg.point1.y;
      double lo = 0, hi = 1;
      bool empty = false;
      const double h[2][2] = {{cross(e1x, e1y, ax, ay), cross(e1x, e1y, vx, vy)},
                              {cross(ax, ay, e2x, e2y), cross(vx, vy, e2x, e2y)}};
      for (const auto& [c0, c1] : h) {
        if (c1 == 0)
          empty = empty || c0 < 0;
        else if (c1 > 0)
          lo = std::max(lo, -c0 / c1);
        else
          hi = std::min(hi, -c0 / c1);
      }
      if (empty || lo > hi)
        continue;
      const double foot = std::clamp(-(ax * vx + ay * vy) / (vx * vx + vy * vy), lo, hi);
      best = std::min(best, std::hypot(ax + foot * vx, ay + foot * vy));
    }
    return best;
  }

  const std::vector<localizer::RangeSensorMount>& mounts() const { return mounts_; }

 private:
  std::vector<mrpt::math::TSegment2D> segments_;
  std::vector<localizer::RangeSensorMount> mounts_;
};

}  // namespace hycar::test
