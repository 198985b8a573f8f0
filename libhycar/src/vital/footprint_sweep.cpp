#include "hycar/vital/footprint_sweep.h"

#include <mrpt/math/TPose2D.h>

#include <algorithm>
#include <cmath>

namespace hycar::vital {

namespace {

constexpr int kSteps = 5;          // poses tested along the arc
constexpr int kBisections = 8;     // turn reduced to within 1/256 of the wanted one
constexpr double kClosing = 1e-4;  // m: nearer than this counts as closing in, not noise

// Where the robot is after travelling `distance` while turning by `dtheta`, on a circular arc
// (a rotation on the spot when it does not travel).
mrpt::math::TPose2D along_arc(double distance, double dtheta) {
  if (std::abs(dtheta) < 1e-9)
    return {distance, 0, 0};
  const double r = distance / dtheta;
  return {r * std::sin(dtheta), r * (1 - std::cos(dtheta)), dtheta};
}

}  // namespace

FootprintSweep::FootprintSweep(const RobotModel& robot,
                               const std::vector<mrpt::math::TPoint2D>& echoes, double margin,
                               double horizon)
    : drive_(robot.drive),
      half_length_(robot.length / 2),
      half_width_(robot.width / 2),
      wheelbase_(robot.wheelbase),
      margin_(margin),
      horizon_(horizon) {
  for (const auto& e : echoes) {
    if (outside_distance(e) < margin_)
      near_.push_back(e);
  }
}

double FootprintSweep::outside_distance(const mrpt::math::TPoint2D& p) const {
  const double dx = std::max(std::abs(p.x) - half_length_, 0.0);
  const double dy = std::max(std::abs(p.y) - half_width_, 0.0);
  return std::hypot(dx, dy);
}

bool FootprintSweep::closes_in(const Command& c) const {
  const double distance = c.speed * horizon_;
  const double dtheta = drive_ == Drive::Ackermann
                            ? (wheelbase_ > 0 ? distance * std::tan(c.turn) / wheelbase_ : 0)
                            : c.turn * horizon_;
  if (near_.empty() || dtheta == 0)
    return false;
  for (int k = 1; k <= kSteps; ++k) {
    const double f = static_cast<double>(k) / kSteps;
    const mrpt::math::TPose2D pose = along_arc(f * distance, f * dtheta);
    const double cs = std::cos(pose.phi), sn = std::sin(pose.phi);
    for (const auto& e : near_) {
      // The echo in the frame of the robot at that pose, and had it driven straight.
      const double x = e.x - pose.x, y = e.y - pose.y;
      const double turned = outside_distance({cs * x + sn * y, -sn * x + cs * y});
      const double straight = outside_distance({e.x - f * distance, e.y});
      if (turned < std::min(straight, outside_distance(e)) - kClosing)
        return true;
    }
  }
  return false;
}

Command FootprintSweep::nearest_safe(const Command& c) const {
  if (!closes_in(c))
    return c;
  // Straight never closes in: keep the largest share of the wanted turn that does not either.
  double safe = 0, unsafe = 1;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = (safe + unsafe) / 2;
    (closes_in({c.speed, mid * c.turn}) ? unsafe : safe) = mid;
  }
  return {c.speed, safe * c.turn};
}

}  // namespace hycar::vital
