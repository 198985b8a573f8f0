#pragma once

// A small recorded run made in the test itself with MRPT's own classes, so that the rawlog tests
// need no dataset: a robot with a laser drives through a room with a pillar, and its odometry
// and scans are written as MRPT rawlogs (both formats) next to the room's grid.

#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "hycar/maps/grid_map.h"
#include "hycar/maps/grid_options.h"
#include "hycar/maps/polygon_map.h"
#include "support/exact_ray_caster.h"

namespace hycar::test {

inline constexpr double kRoomResolution = 0.05;
inline constexpr int kScanBeams = 181;
inline constexpr double kScanRange = 5.0;
inline constexpr double kFirstTime = 1700000000.0;
inline constexpr double kStepTime = 0.2;

// 6 x 4 m with a pillar and a notch, so that no pose looks like another.
inline maps::PolygonMap synthetic_room_polygons() {
  using mrpt::math::TPoint2D;
  using mrpt::math::TPolygon2D;
  maps::PolygonWithHoles p;
  p.outer = TPolygon2D(std::vector<TPoint2D>{
      {0, 0}, {6, 0}, {6, 4}, {2.5, 4}, {2.5, 3.4}, {1.5, 3.4}, {1.5, 4}, {0, 4}});
  p.holes.push_back(
      TPolygon2D(std::vector<TPoint2D>{{4.6, 2.6}, {5.0, 2.6}, {5.0, 3.0}, {4.6, 3.0}}));
  return maps::PolygonMap({p});
}

inline maps::GridMap synthetic_room() {
  maps::GridOptions o;
  o.resolution = kRoomResolution;
  o.robot_radius = 0.1;
  return maps::GridMap::rasterize(synthetic_room_polygons(), o);
}

// Straight along x, a left turn, then straight up: 40 steps.
inline std::vector<mrpt::math::TPose2D> synthetic_path() {
  std::vector<mrpt::math::TPose2D> path{{1.0, 1.0, 0.0}};
  auto move = [&](double forward, double turn) {
    const auto& p = path.back();
    path.push_back({p.x + forward * std::cos(p.phi), p.y + forward * std::sin(p.phi),
                    mrpt::math::wrapToPi(p.phi + turn)});
  };
  for (int i = 0; i < 20; ++i)
    move(0.1, 0);
  for (int i = 0; i < 10; ++i)
    move(0.1, std::numbers::pi / 20);
  for (int i = 0; i < 10; ++i)
    move(0.1, 0);
  return path;
}

inline const mrpt::poses::CPose3D& synthetic_laser_pose() {
  static const mrpt::poses::CPose3D pose(0.1, 0, 0.2, 0, 0, 0);
  return pose;
}

// The laser's scan from `robot`, measured on the room's polygons (not its grid, which the code
// under test ray-casts on); beams that see nothing within range are invalid, as a real scanner
// reports them.
inline mrpt::obs::CObservation2DRangeScan::Ptr synthetic_scan(const ExactRayCaster& world,
                                                              const mrpt::math::TPose2D& robot,
                                                              double time) {
  auto scan = mrpt::obs::CObservation2DRangeScan::Create();
  scan->sensorLabel = "LASER";
  scan->aperture = static_cast<float>(std::numbers::pi);
  scan->rightToLeft = true;
  scan->maxRange = static_cast<float>(kScanRange);
  scan->stdError = 0.01f;
  scan->sensorPose = synthetic_laser_pose();
  scan->timestamp = mrpt::Clock::fromDouble(time);
  scan->resizeScan(kScanBeams);
  const auto& s = synthetic_laser_pose();
  const double c = std::cos(robot.phi), sn = std::sin(robot.phi);
  for (int i = 0; i < kScanBeams; ++i) {
    const double r = world.range(robot.x + c * s.x() - sn * s.y(), robot.y + sn * s.x() + c * s.y(),
                                 robot.phi + s.yaw() + scan->getScanAngle(i), kScanRange);
    const bool valid = r < kScanRange - 1e-6;
    scan->setScanRange(i, static_cast<float>(valid ? r : kScanRange));
    scan->setScanRangeValidity(i, valid);
  }
  return scan;
}

inline double synthetic_time(std::size_t step) {
  return kFirstTime + kStepTime * static_cast<double>(step);
}

// Actions-sensory frames format: per step the odometry since the last scan, then the scan.
// Uncompressed unless `gz`, so that a test can cut it at a known byte.
inline void write_actions_rawlog(const std::filesystem::path& file, const maps::PolygonMap& walls,
                                 const std::vector<mrpt::math::TPose2D>& path, bool gz) {
  const ExactRayCaster oracle(walls);
  auto write = [&](mrpt::io::CStream& stream) {
    auto out = mrpt::serialization::archiveFrom(stream);
    for (std::size_t k = 0; k < path.size(); ++k) {
      const mrpt::poses::CPose2D increment =
          k == 0 ? mrpt::poses::CPose2D()
                 : mrpt::poses::CPose2D(path[k]) - mrpt::poses::CPose2D(path[k - 1]);
      mrpt::obs::CActionRobotMovement2D motion;
      motion.computeFromOdometry(increment, {});
      motion.timestamp = mrpt::Clock::fromDouble(synthetic_time(k));
      mrpt::obs::CActionCollection actions;
      actions.insert(motion);
      out << actions;
      mrpt::obs::CSensoryFrame frame;
      frame.insert(synthetic_scan(oracle, path[k], synthetic_time(k)));
      out << frame;
    }
  };
  if (gz) {
    mrpt::io::CFileGZOutputStream stream(file.string());
    write(stream);
  } else {
    mrpt::io::CFileOutputStream stream(file.string());
    write(stream);
  }
}

// Observations-only format: an absolute odometry observation before every scan.
inline void write_observations_rawlog(const std::filesystem::path& file,
                                      const maps::PolygonMap& walls,
                                      const std::vector<mrpt::math::TPose2D>& path) {
  const ExactRayCaster oracle(walls);
  mrpt::io::CFileGZOutputStream stream(file.string());
  auto out = mrpt::serialization::archiveFrom(stream);
  // Odometry in its own frame, which starts elsewhere than the map's.
  const mrpt::poses::CPose2D odometry_origin(-3.0, 2.0, 1.0);
  const mrpt::poses::CPose2D first(path.front());
  for (std::size_t k = 0; k < path.size(); ++k) {
    mrpt::obs::CObservationOdometry odometry;
    odometry.odometry = odometry_origin + (mrpt::poses::CPose2D(path[k]) - first);
    odometry.timestamp = mrpt::Clock::fromDouble(synthetic_time(k) - 0.01);
    out << odometry;
    out << *synthetic_scan(oracle, path[k], synthetic_time(k));
  }
}

// The run's scans at their true poses, as a map builder would have left them.
inline void write_simplemap(const std::filesystem::path& file, const maps::PolygonMap& walls,
                            const std::vector<mrpt::math::TPose2D>& path) {
  const ExactRayCaster oracle(walls);
  mrpt::maps::CSimpleMap map;
  for (std::size_t k = 0; k < path.size(); ++k) {
    auto frame = mrpt::obs::CSensoryFrame::Create();
    frame->insert(synthetic_scan(oracle, path[k], synthetic_time(k)));
    // The by-reference overloads of MRPT 2.5.8 assert on the pose they have not yet copied.
    map.insert(mrpt::poses::CPose3DPDFGaussian::Create(
                   mrpt::poses::CPose3D(mrpt::poses::CPose2D(path[k]))),
               frame);
  }
  mrpt::io::CFileGZOutputStream stream(file.string());
  mrpt::serialization::archiveFrom(stream) << map;
}

inline void write_gridmap(const std::filesystem::path& file, const maps::GridMap& grid) {
  mrpt::io::CFileGZOutputStream stream(file.string());
  mrpt::serialization::archiveFrom(stream) << grid.to_mrpt();
}

inline void cut_file(const std::filesystem::path& file, double keep) {
  const auto size = std::filesystem::file_size(file);
  std::filesystem::resize_file(file, static_cast<std::uintmax_t>(static_cast<double>(size) * keep));
}

}  // namespace hycar::test
