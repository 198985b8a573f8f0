#include "simrob3d/scene/run_scene.h"

#include <mrpt/opengl/CAssimpModel.h>
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/CCylinder.h>
#include <mrpt/opengl/CPointCloud.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfTriangles.h>
#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "simrob3d/scenario.h"
#include "simrob3d/world.h"

namespace simrob3d {
namespace gl = mrpt::opengl;
using mrpt::math::TPoint2D;
using mrpt::math::TPoint3D;
using mrpt::math::TPose2D;
using mrpt::poses::CPose3D;

namespace {

constexpr double kPi = std::numbers::pi;
const mrpt::img::TColor kWall(150, 150, 160), kObstacle(255, 140, 0), kWheel(40, 40, 40);
const mrpt::img::TColor kEcho(60, 190, 60, 70), kNoEcho(170, 170, 170, 35);
const mrpt::img::TColor kLeftOut(230, 30, 30, 150);
const mrpt::img::TColor kRobot(RunScene::kRobotRgb[0], RunScene::kRobotRgb[1],
                               RunScene::kRobotRgb[2]);
// Drawings lie just above the floor, in this order from the bottom, so that none hides another.
constexpr double kCellsZ = 0.002, kLinesZ = 0.004;

// A wall face as two triangles from the floor to `top`.
void add_face(gl::CSetOfTriangles& faces, const TPoint2D& a, const TPoint2D& b, double top) {
  gl::TTriangle lower(TPoint3D(a.x, a.y, 0), TPoint3D(b.x, b.y, 0), TPoint3D(b.x, b.y, top));
  gl::TTriangle upper(TPoint3D(a.x, a.y, 0), TPoint3D(b.x, b.y, top), TPoint3D(a.x, a.y, top));
  for (gl::TTriangle* t : {&lower, &upper}) {
    t->setColor(kWall);
    t->computeNormals();
    faces.insertTriangle(*t);
  }
}

mrpt::img::TColor colour_of(const FigureLayer& layer) {
  return mrpt::img::TColor(layer.bgr[2], layer.bgr[1], layer.bgr[0]);
}

// A cone with its apex at `apex`, opening by `half` either side of `axis` (rad, in the plane),
// `length` long: MRPT's cylinders stand on +Z from their base, so the cone is tipped over onto
// +X (pitch) and then turned to its axis (yaw).
gl::CCylinder::Ptr cone(const TPoint2D& apex, double z, double axis, double half, double length,
                        const mrpt::img::TColor& colour) {
  auto c = gl::CCylinder::Create(0.0f, static_cast<float>(length * std::tan(half)),
                                 static_cast<float>(length));
  c->setHasBases(false, false);
  c->setSlicesCount(16);
  c->setPose(CPose3D(apex.x, apex.y, z, axis, kPi / 2, 0));
  c->setColor_u8(colour);
  return c;
}

}  // namespace

RunScene::RunScene(const Scenario& sc, const World& world,
                   const std::vector<RangeSensorSpec>& sensors)
    : scene_(gl::COpenGLScene::Create()),
      sensors_(sensors),
      body_(gl::CSetOfObjects::Create()),
      readings_(gl::CSetOfObjects::Create()),
      obstacles_(gl::CSetOfObjects::Create()),
      layers_(gl::CSetOfObjects::Create()),
      pose_{sc.robot.start_x, sc.robot.start_y, sc.robot.start_theta_deg * kPi / 180},
      sensor_height_(sc.world.sensor_height),
      robot_size_(std::max(sc.robot.length, sc.robot.width)) {
  for (std::size_t i = 0; i < sensors_.size(); ++i)
    sensor_index_[sensors_[i].id] = i;
  scene_->getViewport()->setCustomBackgroundColor(mrpt::img::TColorf(0.95f, 0.96f, 1.0f));
  add_world(sc, world);
  add_robot(sc);
  for (const auto& o : {layers_, obstacles_, readings_, body_})
    scene_->insert(o);
  body_->setPose(CPose3D(pose_.x, pose_.y, 0, pose_.phi, 0, 0));
  show_obstacles(world);
}

void RunScene::add_world(const Scenario& sc, const World& world) {
  bool any = false;
  for (const Ring& ring : world.walls()) {
    for (const TPoint2D& p : ring) {
      min_x_ = any ? std::min(min_x_, p.x) : p.x;
      max_x_ = any ? std::max(max_x_, p.x) : p.x;
      min_y_ = any ? std::min(min_y_, p.y) : p.y;
      max_y_ = any ? std::max(max_y_, p.y) : p.y;
      any = true;
    }
  }
  const double margin = 0.05 * std::max(max_x_ - min_x_, max_y_ - min_y_);
  auto floor = gl::CBox::Create(TPoint3D(min_x_ - margin, min_y_ - margin, -0.01),
                                TPoint3D(max_x_ + margin, max_y_ + margin, 0));
  floor->setColor_u8(230, 228, 220);
  scene_->insert(floor);
  if (!sc.world.model.empty()) {
    // The model as its author drew it, with its materials, in the frame the simulator cuts it
    // in: scaled to metres, Z up (assimp reads .3ds files Y up, as do models said to be).
    auto model = gl::CAssimpModel::Create();
    const std::string file = sc.resolve(sc.world.model).string();
    model->loadScene(file);
    model->setScale(static_cast<float>(sc.world.model_metres_per_unit));
    std::string lower = file;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    const bool y_up = sc.world.model_up_axis == UpAxis::Y || lower.ends_with(".3ds");
    model->setPose(CPose3D(0, 0, 0, 0, 0, y_up ? kPi / 2 : 0));
    const auto box = model->getBoundingBox();
    model->setPose(CPose3D(0, 0, -box.min.z, 0, 0, y_up ? kPi / 2 : 0));
    top_ = box.max.z - box.min.z;
    scene_->insert(model);
    return;
  }
  top_ = sc.world.wall_height;
  auto walls = gl::CSetOfTriangles::Create();
  for (const Ring& ring : world.walls()) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      add_face(*walls, ring[i], ring[(i + 1) % ring.size()], top_);
  }
  scene_->insert(walls);
}

// A box for the body over four wheels, the front marked by a white stripe; the sensors sit at
// [world] sensor_height, and the body stands that high.
void RunScene::add_robot(const Scenario& sc) {
  const double l = sc.robot.length, w = sc.robot.width;
  const double wheel = std::min(0.25 * sensor_height_, 0.2 * w);
  auto body =
      gl::CBox::Create(TPoint3D(-l / 2, -w / 2, wheel), TPoint3D(l / 2, w / 2, sensor_height_));
  body->setColor_u8(kRobot);
  body_->insert(body);
  auto front = gl::CBox::Create(TPoint3D(0.3 * l, -0.3 * w, sensor_height_),
                                TPoint3D(0.45 * l, 0.3 * w, sensor_height_ + 0.002));
  front->setColor_u8(255, 255, 255);
  body_->insert(front);
  for (const double x : {-0.3 * l, 0.3 * l}) {
    for (const double y : {-w / 2, w / 2}) {
      auto tyre = gl::CCylinder::Create(static_cast<float>(wheel), static_cast<float>(wheel),
                                        static_cast<float>(0.15 * w));
      // Axle across the body: the cylinder's +Z turned onto the robot's y.
      tyre->setPose(CPose3D(x, y > 0 ? y : y - 0.15 * w, wheel, 0, 0, -kPi / 2));
      tyre->setColor_u8(kWheel);
      body_->insert(tyre);
    }
  }
}

void RunScene::show(const CycleRecord& c, const World& world, const FrameDrawing& drawing) {
  pose_ = c.truth;
  body_->setPose(CPose3D(pose_.x, pose_.y, 0, pose_.phi, 0, 0));
  show_readings(c, drawing);
  show_obstacles(world);
  show_layers(drawing);
}

// Each reading as its sensor saw it from the robot's true pose: a sonar's cone out to the range,
// a beam's line; green where something answered, pale where nothing did, red where the
// localizer left it out.
void RunScene::show_readings(const CycleRecord& c, const FrameDrawing& drawing) {
  readings_->clear();
  if (!c.frame)
    return;
  auto beams = gl::CSetOfLines::Create();
  beams->setLineWidth(1.5f);
  beams->setColor_u8(kEcho.R, kEcho.G, kEcho.B);
  for (int i = 0; i < c.frame->reading_count; ++i) {
    const SR3_Reading& r = c.frame->readings[i];
    const auto at = sensor_index_.find(r.sensor_id);
    if (at == sensor_index_.end())
      continue;
    const RangeSensorSpec& s = sensors_[at->second];
    const ReadingRay ray = reading_ray(s, r, c.truth);
    const TPoint2D origin = ray.origin;
    const double axis = ray.axis;
    const bool left_out = drawing.leaves_out(r.sensor_id, r.beam);
    const double range = std::max(0.0, r.range);
    if (s.kind == SR3_SONAR && s.aperture > 0) {
      const auto& colour = left_out ? kLeftOut : r.range < s.max_range ? kEcho : kNoEcho;
      readings_->insert(cone(origin, s.z, axis, s.aperture / 2, range, colour));
    } else {
      beams->appendLine(origin.x, origin.y, s.z, origin.x + range * std::cos(axis),
                        origin.y + range * std::sin(axis), s.z);
    }
  }
  readings_->insert(beams);
}

void RunScene::show_obstacles(const World& world) {
  obstacles_->clear();
  const double height = std::min(top_, 2 * sensor_height_ + robot_size_);
  const auto& specs = world.obstacles();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (!world.obstacle_present(i))
      continue;
    const TPoint2D at = world.obstacle_position(i);
    const ObstacleSpec& o = specs[i];
    gl::CRenderizable::Ptr shape;
    if (o.shape == ObstacleShape::Circle) {
      shape = gl::CCylinder::Create(static_cast<float>(o.radius), static_cast<float>(o.radius),
                                    static_cast<float>(height));
    } else {
      shape = gl::CBox::Create(TPoint3D(-o.length / 2, -o.width / 2, 0),
                               TPoint3D(o.length / 2, o.width / 2, height));
    }
    shape->setPose(CPose3D(at.x, at.y, 0, o.theta, 0, 0));
    shape->setColor_u8(kObstacle);
    shape->setName(o.name);
    obstacles_->insert(shape);
  }
}

// The observers' layers on the floor: cells as squares, lines, markers as points.
void RunScene::show_layers(const FrameDrawing& drawing) {
  layers_->clear();
  for (const FigureLayer& layer : drawing.layers) {
    const mrpt::img::TColor colour = colour_of(layer);
    if (!layer.cells.empty()) {
      auto cells = gl::CSetOfTriangles::Create();
      const double h = layer.cell_size / 2;
      for (const TPoint2D& p : layer.cells) {
        gl::TTriangle a(TPoint3D(p.x - h, p.y - h, kCellsZ), TPoint3D(p.x + h, p.y - h, kCellsZ),
                        TPoint3D(p.x + h, p.y + h, kCellsZ));
        gl::TTriangle b(TPoint3D(p.x - h, p.y - h, kCellsZ), TPoint3D(p.x + h, p.y + h, kCellsZ),
                        TPoint3D(p.x - h, p.y + h, kCellsZ));
        for (gl::TTriangle* t : {&a, &b}) {
          t->setColor(colour);
          t->computeNormals();
          cells->insertTriangle(*t);
        }
      }
      layers_->insert(cells);
    }
    if (!layer.lines.empty()) {
      auto lines = gl::CSetOfLines::Create();
      lines->setLineWidth(2.0f);
      lines->setColor_u8(colour);
      for (const auto& line : layer.lines) {
        for (std::size_t i = 1; i < line.size(); ++i)
          lines->appendLine(line[i - 1].x, line[i - 1].y, kLinesZ, line[i].x, line[i].y, kLinesZ);
      }
      layers_->insert(lines);
    }
    if (!layer.markers.empty()) {
      auto points = gl::CPointCloud::Create();
      points->setPointSize(4.0f);
      points->setColor_u8(colour);
      for (const TPoint2D& p : layer.markers)
        points->insertPoint(static_cast<float>(p.x), static_cast<float>(p.y),
                            static_cast<float>(kLinesZ));
      layers_->insert(points);
    }
  }
}

gl::CCamera RunScene::chase_camera() const {
  gl::CCamera camera;
  camera.setPointingAt(pose_.x, pose_.y, sensor_height_ / 2);
  camera.setAzimuthDegrees(static_cast<float>(pose_.phi * 180 / kPi + 180));
  camera.setElevationDegrees(55.0f);
  camera.setZoomDistance(static_cast<float>(std::max(20 * robot_size_, 1.0)));
  return camera;
}

gl::CCamera RunScene::fixed_camera() const {
  gl::CCamera camera;
  camera.setPointingAt((min_x_ + max_x_) / 2, (min_y_ + max_y_) / 2, 0);
  camera.setAzimuthDegrees(-60.0f);
  camera.setElevationDegrees(55.0f);
  camera.setZoomDistance(
      static_cast<float>(2.2 * std::max({max_x_ - min_x_, max_y_ - min_y_, 1.0})));
  return camera;
}

}  // namespace simrob3d
