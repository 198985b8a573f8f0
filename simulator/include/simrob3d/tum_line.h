#pragma once

#include <mrpt/math/TPose2D.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace simrob3d {

// One line of a TUM trajectory file: "t x y z qx qy qz qw", the planar pose as a yaw quaternion.
inline std::string tum_line(double t, const mrpt::math::TPose2D& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", t, p.x, p.y,
                std::sin(p.phi / 2), std::cos(p.phi / 2));
  return buf;
}

}  // namespace simrob3d
