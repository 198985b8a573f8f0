#include "hycar/localizer/pose_estimate.h"

#include <mrpt/math/wrap2pi.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

namespace hycar::localizer {
namespace {

std::int64_t bin_key(std::int64_t ix, std::int64_t iy) {
  return (ix << 32) ^ (iy & 0xffffffff);
}

struct Mean {
  double x = 0, y = 0, theta = 0, weight = 0;
};

// Weighted mean of the particles within `radius` of (cx, cy), heading as the angle of the mean
// unit vector; cosines and sines of the headings come precomputed.
Mean mean_near(const std::vector<WeightedPose>& particles, const std::vector<double>& cos_phi,
               const std::vector<double>& sin_phi, double cx, double cy, double radius) {
  double sx = 0, sy = 0, sc = 0, ss = 0, sw = 0;
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto& p = particles[i];
    const double dx = p.pose.x - cx, dy = p.pose.y - cy;
    if (dx * dx + dy * dy > r2 || !(p.weight > 0))
      continue;
    sx += p.weight * p.pose.x;
    sy += p.weight * p.pose.y;
    sc += p.weight * cos_phi[i];
    ss += p.weight * sin_phi[i];
    sw += p.weight;
  }
  if (!(sw > 0))
    return {cx, cy, 0, 0};
  return {sx / sw, sy / sw, std::atan2(ss, sc), sw};
}

}  // namespace

PoseEstimate estimate_pose(const std::vector<WeightedPose>& particles,
                           const EstimateOptions& options) {
  if (particles.empty())
    throw std::invalid_argument("estimate_pose: no particles");
  double total = 0;
  for (const auto& p : particles)
    total += p.weight > 0 ? p.weight : 0.0;
  if (!(total > 0) || !std::isfinite(total))
    throw std::invalid_argument("estimate_pose: the particles carry no weight");

  const double cell = options.cluster_radius;
  std::unordered_map<std::int64_t, double> bins;
  bins.reserve(particles.size());
  for (const auto& p : particles) {
    if (p.weight > 0) {
      bins[bin_key(static_cast<std::int64_t>(std::floor(p.pose.x / cell)),
                   static_cast<std::int64_t>(std::floor(p.pose.y / cell)))] += p.weight;
    }
  }
  // The heaviest 3 x 3 block; ties go to the lowest key so that the result does not depend on
  // the hash map's iteration order.
  double best = -1;
  std::int64_t best_ix = 0, best_iy = 0;
  for (const auto& [key, w] : bins) {
    (void)w;
    const std::int64_t ix = key >> 32;
    const std::int64_t iy = static_cast<std::int32_t>(key & 0xffffffff);
    double block = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const auto it = bins.find(bin_key(ix + dx, iy + dy));
        if (it != bins.end())
          block += it->second;
      }
    }
    if (block > best || (block == best && (ix < best_ix || (ix == best_ix && iy < best_iy)))) {
      best = block;
      best_ix = ix;
      best_iy = iy;
    }
  }
  std::vector<double> cos_phi(particles.size()), sin_phi(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    // Read once: after the store of the cosine, which might alias it, the compiler would read
    // the heading again and could not take both from one sincos.
    const double phi = particles[i].pose.phi;
    cos_phi[i] = std::cos(phi);
    sin_phi[i] = std::sin(phi);
  }
  Mean m = mean_near(particles, cos_phi, sin_phi, (best_ix + 0.5) * cell, (best_iy + 0.5) * cell,
                     1.5 * cell);
  for (int i = 0; i < 2; ++i) {
    const Mean refined = mean_near(particles, cos_phi, sin_phi, m.x, m.y, cell);
    if (refined.weight > 0)
      m = refined;
  }

  PoseEstimate e;
  e.pose = {m.x, m.y, m.theta};
  e.cluster_weight = m.weight / total;
  const double cr2 = options.certainty_radius * options.certainty_radius;
  const double gr2 = options.grouped_radius * options.grouped_radius;
  const double kr2 = cell * cell;
  double certain = 0, d2 = 0, t2 = 0, cluster_w = 0;
  std::size_t grouped = 0;
  mrpt::math::CMatrixDouble33 cov;
  cov.setZero();
  for (const auto& p : particles) {
    const double w = p.weight > 0 ? p.weight : 0.0;
    const double dx = p.pose.x - m.x, dy = p.pose.y - m.y;
    const double raw = p.pose.phi - m.theta;
    // Mostly in range already, and wrapToPi is an fmod per particle.
    const double dt = std::abs(raw) < std::numbers::pi ? raw : mrpt::math::wrapToPi(raw);
    const double r2 = dx * dx + dy * dy;
    d2 += w * r2;
    t2 += w * dt * dt;
    if (r2 <= cr2 && std::abs(dt) <= options.certainty_heading)
      certain += w;
    if (r2 <= gr2)
      ++grouped;
    if (r2 <= kr2 && w > 0) {
      const double v[3] = {dx, dy, dt};
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b)
          cov(a, b) += w * v[a] * v[b];
      }
      cluster_w += w;
    }
  }
  if (cluster_w > 0)
    cov *= 1.0 / cluster_w;
  e.cov = cov;
  e.certainty = certain / total;
  e.dispersion_xy = std::sqrt(d2 / total);
  e.dispersion_theta = std::sqrt(t2 / total);
  e.grouped = static_cast<double>(grouped) / static_cast<double>(particles.size());
  return e;
}

}  // namespace hycar::localizer
