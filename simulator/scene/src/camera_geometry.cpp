#include "simrob3d/scene/camera_geometry.h"

#include <Eigen/Dense>

#include <cmath>
#include <numbers>

namespace simrob3d {

namespace {

// The camera's eye and its frame: forward, right and up, unit vectors.
struct Eye {
  Eigen::Vector3d at, forward, side, up;
  double tan_half_fov, aspect;
};

Eye eye_of(const CameraGeometry& g) {
  const auto& c = g.camera;
  constexpr double kDeg = std::numbers::pi / 180;
  const double az = c.getAzimuthDegrees() * kDeg, el = c.getElevationDegrees() * kDeg;
  const Eigen::Vector3d target(c.getPointingAtX(), c.getPointingAtY(), c.getPointingAtZ());
  Eye e;
  e.at = target + c.getZoomDistance() * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                                        std::cos(el) * std::sin(az), std::sin(el));
  e.forward = (target - e.at).normalized();
  e.side = e.forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  e.up = e.side.cross(e.forward);
  e.tan_half_fov = std::tan(c.getProjectiveFOVdeg() * kDeg / 2);
  e.aspect = static_cast<double>(g.width) / g.height;
  return e;
}

}  // namespace

std::optional<mrpt::math::TPoint2D> CameraGeometry::project(const mrpt::math::TPoint3D& p) const {
  const Eye e = eye_of(*this);
  const Eigen::Vector3d rel = Eigen::Vector3d(p.x, p.y, p.z) - e.at;
  const double depth = rel.dot(e.forward);
  if (depth <= 0)
    return std::nullopt;
  return mrpt::math::TPoint2D(
      width / 2.0 * (1 + rel.dot(e.side) / depth / (e.tan_half_fov * e.aspect)),
      height / 2.0 * (1 - rel.dot(e.up) / depth / e.tan_half_fov));
}

std::optional<mrpt::math::TPoint2D> CameraGeometry::floor_point(double u, double v) const {
  const Eye e = eye_of(*this);
  const double x = (2 * u / width - 1) * e.tan_half_fov * e.aspect;
  const double y = (1 - 2 * v / height) * e.tan_half_fov;
  const Eigen::Vector3d ray = e.forward + x * e.side + y * e.up;
  if (ray.z() >= 0)
    return std::nullopt;
  const double t = -e.at.z() / ray.z();
  return mrpt::math::TPoint2D(e.at.x() + t * ray.x(), e.at.y() + t * ray.y());
}

}  // namespace simrob3d
