#pragma once

// The L-shaped room the localizer's tests drive a sonar ring through: its paths, the map, grid
// and simulated ring built once, and the options and checks the tests share. Inline in
// hycar::test, since the test executables are unity builds.

#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "hycar/localizer/localizer.h"
#include "hycar/localizer/sonar_model_options.h"
#include "support/sonar_robot.h"

namespace hycar::test {

inline std::string pose_text(const mrpt::math::TPose2D& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.4f %.4f %.3f", p.x, p.y, p.phi / kDeg);
  return buf;
}

inline localizer::LocalizerOptions local_options(const mrpt::math::TPose2D& at,
                                                 int particles = 500) {
  localizer::LocalizerOptions o;
  o.particles = particles;
  o.init = localizer::InitMode::Local;
  o.init_pose = pose_text(at);
  return o;
}

inline localizer::LocalizerOptions global_options(int particles) {
  localizer::LocalizerOptions o;
  o.particles = particles;
  o.init = localizer::InitMode::Global;
  return o;
}

// Along the bottom arm, a little back, up the left arm and west above the pillar: 159 updates
// through places the sonars tell apart and places they hardly do.
inline const mrpt::math::TPose2D kStartA{0.16, 0.24, 0};
inline const std::vector<Leg> kPathA{{.forward = 1.10},   {.turn = 90 * kDeg}, {.forward = 0.10},
                                     {.turn = 90 * kDeg}, {.forward = 0.56},   {.turn = -90 * kDeg},
                                     {.forward = 0.50},   {.turn = 90 * kDeg}, {.forward = 0.20}};

// From the upper arm facing west, south past the pillar and east along the bottom: 95 updates.
inline const mrpt::math::TPose2D kStartB{0.62, 0.86, 180 * kDeg};
inline const std::vector<Leg> kPathB{{.forward = 0.12},
                                     {.turn = 90 * kDeg},
                                     {.forward = 0.62},
                                     {.turn = 90 * kDeg},
                                     {.forward = 0.80}};

// Built once: the map is read-only and every Localizer builds its own table from the grid.
struct Rig {
  maps::PolygonMap map = l_room();
  maps::GridMap grid = grid_of(map);
  RangeSimulator sim{map, sonar_ring()};
};

inline const Rig& rig() {
  static const Rig r;
  return r;
}

inline bool correct(const localizer::LocalizerState& s, const mrpt::math::TPose2D& truth,
                    double xy = 0.05, double heading = 10 * kDeg) {
  return distance_xy(s.estimate.pose, truth) < xy &&
         heading_error(s.estimate.pose, truth) < heading;
}

// The estimates of a global localization along the first `updates` steps of path A.
inline std::vector<mrpt::math::TPose2D> run_global(std::uint64_t seed, int updates = 40) {
  const Rig& r = rig();
  localizer::Localizer loc(global_options(500), localizer::SonarModelOptions{}, r.grid,
                           sonar_ring(), seed);
  std::vector<mrpt::math::TPose2D> out;
  mrpt::math::TPose2D truth = kStartA;
  const auto odometry = odometry_of(kPathA);
  for (int i = 0; i < updates; ++i) {
    truth = compose(truth, odometry[i]);
    out.push_back(loc.update(odometry[i], r.sim.read(truth)).estimate.pose);
  }
  return out;
}

inline bool same(const std::vector<mrpt::math::TPose2D>& a,
                 const std::vector<mrpt::math::TPose2D>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].phi != b[i].phi)
      return false;
  }
  return true;
}

}  // namespace hycar::test
