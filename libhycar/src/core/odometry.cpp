#include "hycar/core/odometry.h"

#include <mrpt/poses/CPose2D.h>

namespace hycar {

namespace {

mrpt::poses::CPose2D pose(const Odometry& o) {
  return {o.dx, o.dy, o.dtheta};
}
Odometry odometry(const mrpt::poses::CPose2D& p) {
  return {p.x(), p.y(), p.phi()};
}

}  // namespace

Odometry compose(const Odometry& first, const Odometry& second) {
  return odometry(pose(first) + pose(second));
}

Odometry between(const Odometry& from, const Odometry& to) {
  return odometry(pose(to) - pose(from));
}

}  // namespace hycar
