#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt/opengl/CCamera.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfObjects.h>

#include <map>
#include <vector>

#include "simrob3d/cycle_observer.h"
#include "simrob3d/range_sensor.h"

namespace simrob3d {

class World;
struct Scenario;

// The 3-D scene of a run (MRPT's opengl::Scene), one for every way of watching it: the 3-D
// video, the live window, the replay of a finished run. It holds the world (the scenario's 3-D
// model through CAssimpModel, or the walls extruded to [world] wall_height), the robot's body and
// wheels, and per cycle each reading's cone or beam coloured by what it met, the obstacles where
// they stand, and what the observers draw of the controller (estimate, particles, plan, overlay
// cells, goal), which is what any plug-in publishing telemetry and drawings shows.
class RunScene {
 public:
  RunScene(const Scenario& scenario, const World& world,
           const std::vector<RangeSensorSpec>& sensors);

  // Moves everything to the cycle: the robot to its true pose, the cones to its readings, the
  // obstacles to where they stand, the observers' layers to this frame's.
  void show(const CycleRecord& cycle, const World& world, const FrameDrawing& drawing);

  const mrpt::opengl::COpenGLScene& scene() const { return *scene_; }
  mrpt::opengl::COpenGLScene::Ptr shared_scene() const { return scene_; }
  const mrpt::math::TPose2D& robot_pose() const { return pose_; }

  // Behind and above the robot, looking along its heading at it.
  mrpt::opengl::CCamera chase_camera() const;
  // Over the whole world, from its south-west, looking at its centre.
  mrpt::opengl::CCamera fixed_camera() const;

  // The robot body's colour, for tests that look for it in a picture (RGB).
  static constexpr unsigned char kRobotRgb[3] = {0, 80, 200};

 private:
  void add_world(const Scenario& scenario, const World& world);
  void add_robot(const Scenario& scenario);
  void show_readings(const CycleRecord& cycle, const FrameDrawing& drawing);
  void show_obstacles(const World& world);
  void show_layers(const FrameDrawing& drawing);

  mrpt::opengl::COpenGLScene::Ptr scene_;
  std::vector<RangeSensorSpec> sensors_;
  std::map<int, std::size_t> sensor_index_;  // sensor id -> index in sensors_
  mrpt::opengl::CSetOfObjects::Ptr body_;    // body and wheels, in the robot's frame
  mrpt::opengl::CSetOfObjects::Ptr readings_, obstacles_, layers_;
  mrpt::math::TPose2D pose_;  // the robot's, as last shown
  double sensor_height_ = 0.1;
  double robot_size_ = 0.1;  // the footprint's longer side
  double min_x_ = 0, min_y_ = 0, max_x_ = 1, max_y_ = 1, top_ = 0.5;
};

}  // namespace simrob3d
