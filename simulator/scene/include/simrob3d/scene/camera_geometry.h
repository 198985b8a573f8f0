#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPoint3D.h>
#include <mrpt/opengl/CCamera.h>

#include <optional>

namespace simrob3d {

// Where MRPT's orbit camera (eye at the zoom distance from the point it looks at, by azimuth
// and elevation, +Z up, perspective over the picture's height) puts things in a w x h picture,
// pixels counted from the top-left corner: what the live window picks obstacles with and the
// tests check pictures against.
struct CameraGeometry {
  mrpt::opengl::CCamera camera;
  int width = 0, height = 0;

  // The pixel of a point; nullopt for one behind the camera.
  std::optional<mrpt::math::TPoint2D> project(const mrpt::math::TPoint3D& p) const;
  // The floor point (z = 0) under a pixel; nullopt for a pixel above the horizon.
  std::optional<mrpt::math::TPoint2D> floor_point(double u, double v) const;
};

}  // namespace simrob3d
