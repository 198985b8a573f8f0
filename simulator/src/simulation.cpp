#include "simrob3d/simulation.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"
#include "hycar/core/progress.h"
#include "hycar/core/staged_outputs.h"
#include "hycar/experiment/localization_score.h"
#include "hycar/localizer/localizer.h"
#include "hycar/maps/environment.h"
#include "simrob3d/controller_plugin.h"
#include "simrob3d/model_import.h"
#include "simrob3d/range_sensor.h"
#include "simrob3d/trajectory_driver.h"
#include "simrob3d/world.h"

namespace simrob3d {
namespace fs = std::filesystem;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

std::uint64_t module_seed(std::uint64_t run_seed, std::uint64_t module) {
  // splitmix64 of the pair: well-spread, cheap, and stable across platforms.
  std::uint64_t z = run_seed * 0x9E3779B97F4A7C15ull + module + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

namespace {

enum Module : std::uint64_t {
  kActuators = 1,
  kEncoders = 2,
  kSensors = 3,
  kController = 4,
  kLocalizer = 5
};

// The localizer's view of the robot's range sensors: one mount per sonar, infrared sensor and
// laser beam, numbered in the order the frame lists their readings.
struct LocalizerSensors {
  std::vector<hycar::localizer::RangeSensorMount> mounts;
  std::map<std::pair<int, int>, int> mount_of;  // (sensor id, beam) -> mount id

  explicit LocalizerSensors(const std::vector<RangeSensorSpec>& sensors) {
    for (const auto& s : sensors) {
      const int beams = s.kind == SR3_LASER ? s.beams : 1;
      for (int b = 0; b < beams; ++b) {
        double theta = s.theta;
        if (s.kind == SR3_LASER && beams > 1)
          theta = s.theta - s.aperture / 2 + s.aperture * b / (beams - 1);
        const int id = static_cast<int>(mounts.size());
        mounts.push_back({id, s.x, s.y, theta, s.kind == SR3_SONAR ? s.aperture : 0.0, s.min_range,
                          s.max_range});
        mount_of[{s.id, b}] = id;
      }
    }
  }

  std::vector<hycar::localizer::RangeReading> readings(const std::vector<SR3_Reading>& in) const {
    std::vector<hycar::localizer::RangeReading> out;
    out.reserve(in.size());
    for (const auto& r : in)
      out.push_back({mount_of.at({r.sensor_id, r.beam}), r.range});
    return out;
  }
};

// The world's walls from a blueprint: the free-space boundaries, plus a frame around them so that
// "inside an odd number of rings" means solid, as for walls cut from a 3-D model.
std::vector<Ring> rings_from_map(const hycar::maps::PolygonMap& map) {
  std::vector<Ring> rings;
  const auto lo = map.min_corner(), hi = map.max_corner();
  rings.push_back(
      {{lo.x - 1, lo.y - 1}, {hi.x + 1, lo.y - 1}, {hi.x + 1, hi.y + 1}, {lo.x - 1, hi.y + 1}});
  for (const auto& poly : map.free_space()) {
    rings.emplace_back(poly.outer.begin(), poly.outer.end());
    for (const auto& h : poly.holes)
      rings.emplace_back(h.begin(), h.end());
  }
  return rings;
}

TPose2D compose(const TPose2D& p, const Motion& m) {
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  return {p.x + c * m.dx - s * m.dy, p.y + s * m.dx + c * m.dy,
          std::remainder(p.phi + m.dtheta, 2 * M_PI)};
}

std::string tum_line(double t, const TPose2D& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", t, p.x, p.y,
                std::sin(p.phi / 2), std::cos(p.phi / 2));
  return buf;
}

void draw_figure(const fs::path& path, const hycar::maps::Environment& env, const World& world,
                 const std::vector<TPose2D>& truth, const std::vector<TPose2D>& odom,
                 const std::vector<TPose2D>& estimates,
                 const std::vector<std::vector<TPoint2D>>& obstacle_paths) {
  const auto& g = env.grid;
  const double scale = std::max(1.0, 900.0 / std::max(g.width(), g.height()));
  const int w = static_cast<int>(g.width() * scale), h = static_cast<int>(g.height() * scale);
  cv::Mat small(g.height(), g.width(), CV_8UC3);
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      small.at<cv::Vec3b>(g.height() - 1 - cy, cx) =
          g.is_free(cx, cy) ? cv::Vec3b(255, 255, 255) : cv::Vec3b(90, 90, 90);
    }
  }
  cv::Mat img;
  cv::resize(small, img, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
  auto px = [&](const TPoint2D& p) {
    return cv::Point(static_cast<int>(std::lround((p.x - g.x_min()) / g.resolution() * scale)),
                     static_cast<int>(std::lround(h - (p.y - g.y_min()) / g.resolution() * scale)));
  };
  // The world as it really is (it may differ from the map): its walls in red.
  for (const auto& ring : world.walls()) {
    std::vector<cv::Point> pts;
    for (const auto& p : ring)
      pts.push_back(px(p));
    cv::polylines(img, pts, true, cv::Scalar(40, 40, 200), 1, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < obstacle_paths.size(); ++i) {
    std::vector<cv::Point> pts;
    for (const auto& p : obstacle_paths[i])
      pts.push_back(px(p));
    cv::polylines(img, pts, false, cv::Scalar(0, 140, 255), 1, cv::LINE_AA);
    if (!pts.empty())
      cv::circle(img, pts.back(), 4, cv::Scalar(0, 140, 255), cv::FILLED);
  }
  auto path_of = [&](const std::vector<TPose2D>& poses, const cv::Scalar& colour) {
    std::vector<cv::Point> pts;
    for (const auto& p : poses)
      pts.push_back(px({p.x, p.y}));
    cv::polylines(img, pts, false, colour, 2, cv::LINE_AA);
  };
  path_of(odom, cv::Scalar(0, 180, 240));
  path_of(truth, cv::Scalar(200, 80, 0));
  // Dots rather than a line: during global localization the estimate jumps between hypotheses.
  for (const auto& p : estimates)
    cv::circle(img, px({p.x, p.y}), 1, cv::Scalar(180, 0, 180), cv::FILLED, cv::LINE_AA);
  if (!truth.empty())
    cv::circle(img, px({truth.front().x, truth.front().y}), 5, cv::Scalar(0, 160, 0), cv::FILLED);
  for (const auto& c : world.collisions()) {
    const cv::Point p = px(c.where);
    cv::drawMarker(img, p, cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS, 12, 2);
  }
  cv::putText(img,
              estimates.empty()
                  ? "true path (blue), odometry (yellow), world walls (red), obstacles (orange)"
                  : "true path (blue), odometry (yellow), estimate (magenta), world walls (red), "
                    "obstacles (orange)",
              cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  hycar::write_atomically_via_path(path, [&](const fs::path& tmp) {
    if (!cv::imwrite(tmp.string(), img))
      throw std::runtime_error("PNG encoder failed");
  });
}

}  // namespace

Simulation::Metrics Simulation::run(const Scenario& sc, std::uint64_t seed, const fs::path& run_dir,
                                    hycar::Progress* progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto env = hycar::maps::Environment::build(sc.resolve(sc.world.map), sc.maps, false);

  World world;
  if (!sc.world.model.empty()) {
    ModelImportOptions mo;
    mo.metres_per_unit = sc.world.model_metres_per_unit;
    mo.up_axis = sc.world.model_up_axis;
    mo.slice_height = sc.world.sensor_height;
    world.add_walls(slice_model(sc.resolve(sc.world.model), mo));
  } else if (!sc.world.world_dxf.empty()) {
    const auto world_env =
        hycar::maps::Environment::build(sc.resolve(sc.world.world_dxf), sc.maps, false);
    world.add_walls(rings_from_map(world_env.polygons));
  } else {
    world.add_walls(rings_from_map(env.polygons));
  }
  for (const auto& o : sc.obstacles)
    world.add_obstacle(o);
  for (const auto& e : sc.events)
    world.schedule(e);
  world.place_robot(sc.robot.length, sc.robot.width,
                    {sc.robot.start_x, sc.robot.start_y, sc.robot.start_theta_deg * M_PI / 180});

  auto kinematics = Kinematics::create(sc.robot.kinematics_spec());
  const auto sensors = sc.sensors();
  std::vector<SR3_SensorInfo> infos;
  for (const auto& s : sensors)
    infos.push_back(s.info());

  std::unique_ptr<Controller> controller;
  const bool ground_truth_driver = sc.controller.type == ControllerType::Trajectory;
  if (ground_truth_driver) {
    controller = std::make_unique<TrajectoryDriver>(world, sc.trajectory, sc.controller.speed);
  } else {
    controller = ControllerPlugin::load(sc.resolve(sc.controller.library));
  }
  SR3_RobotInfo robot{};
  robot.api_version = SR3_CONTROLLER_API_VERSION;
  robot.kinematics =
      sc.robot.kinematics == KinematicsModel::Ackermann ? SR3_ACKERMANN : SR3_DIFFERENTIAL;
  robot.length = sc.robot.length;
  robot.width = sc.robot.width;
  robot.wheelbase = sc.robot.wheelbase;
  robot.max_speed = sc.robot.max_speed;
  robot.max_turn = sc.robot.max_turn_deg * M_PI / 180;
  robot.cycle_time = sc.run.cycle_time;
  robot.seed = module_seed(seed, kController);
  robot.sensor_count = static_cast<int32_t>(infos.size());
  robot.sensors = infos.data();
  robot.parameters = sc.controller.parameters.c_str();
  controller->start(robot);

  std::mt19937_64 actuators(module_seed(seed, kActuators));
  std::mt19937_64 encoders(module_seed(seed, kEncoders));
  std::mt19937_64 sensing(module_seed(seed, kSensors));

  // The localizer reads the frames the controller reads, and the map, never the world.
  std::unique_ptr<hycar::localizer::Localizer> localizer;
  std::unique_ptr<LocalizerSensors> localizer_sensors;
  std::unique_ptr<hycar::experiment::LocalizationScore> score;
  if (sc.localizer.enabled) {
    localizer_sensors = std::make_unique<LocalizerSensors>(sensors);
    // Its tables can take tens of seconds on a large map, before the first cycle.
    if (progress)
      progress->advance(0, "expected-range tables");
    try {
      localizer = std::make_unique<hycar::localizer::Localizer>(sc.localizer, sc.sonar_model,
                                                                env.grid, localizer_sensors->mounts,
                                                                module_seed(seed, kLocalizer));
    } catch (const hycar::InputError& e) {
      // Checks against the map (an initial pose in a wall) can only run now; they still name
      // the scenario file.
      if (!e.where().file.empty())
        throw;
      hycar::InputLocation where = e.where();
      where.file = sc.file;
      throw hycar::InputError(where, e.problem());
    }
    score =
        std::make_unique<hycar::experiment::LocalizationScore>(hycar::experiment::ScoringOptions{
            sc.localizer.correct_xy, sc.localizer.correct_heading_deg * M_PI / 180,
            sc.localizer.found_cycles});
    if (progress)
      progress->advance(0, "simulating");
  }

  std::ostringstream csv;
  csv << "cycle,time,true_x,true_y,true_theta,odom_dx,odom_dy,odom_dtheta,cmd_speed,cmd_turn,"
         "collisions";
  if (localizer) {
    csv << ",est_x,est_y,est_theta,err_xy,err_theta,certainty,dispersion_xy,dispersion_theta,"
           "grouped,match,localized,particles,filtered,renewed,relocalizing";
  }
  for (const auto& s : sensors) {
    for (int b = 0; b < s.info().beams; ++b) {
      csv << ",r" << s.id;
      if (s.kind == SR3_LASER)
        csv << "_" << b;
    }
  }
  csv << "\n";
  std::string tum_true, tum_odom, tum_est;
  std::vector<TPose2D> estimates;
  std::vector<TPose2D> truth{world.robot_pose()}, odom_path{world.robot_pose()};
  std::vector<std::vector<TPoint2D>> obstacle_paths(sc.obstacles.size());
  std::vector<SR3_Reading> readings;
  Motion odom{};
  std::size_t bumps_seen = 0;
  double distance = 0;
  const double dt = sc.run.cycle_time;
  char buf[128];
  for (int cycle = 0; cycle < sc.run.cycles; ++cycle) {
    const TPose2D pose = world.robot_pose();
    readings.clear();
    for (const auto& s : sensors) {
      if (s.reads_at(static_cast<std::uint64_t>(cycle)))
        read_sensor(world, pose, s, sensing, readings);
    }
    SR3_SensorFrame frame{};
    frame.cycle = static_cast<uint64_t>(cycle);
    frame.time = world.time();
    frame.odom_dx = odom.dx;
    frame.odom_dy = odom.dy;
    frame.odom_dtheta = odom.dtheta;
    frame.reading_count = static_cast<int32_t>(readings.size());
    frame.readings = readings.data();
    frame.bumped = world.collisions().size() > bumps_seen ? 1 : 0;
    bumps_seen = world.collisions().size();
    const SR3_Command command = controller->step(frame);
    const hycar::localizer::LocalizerState* est = nullptr;
    if (localizer) {
      est = &localizer->update({frame.odom_dx, frame.odom_dy, frame.odom_dtheta},
                               localizer_sensors->readings(readings));
      score->add(cycle, *est, pose);
      estimates.push_back(est->estimate.pose);
    }
    if (!std::isfinite(command.speed) || !std::isfinite(command.turn)) {
      throw ControllerError(controller->name(), static_cast<uint64_t>(cycle), "non-finite command");
    }
    const Motion motion = kinematics->advance(command, dt, actuators);
    world.step(motion, dt);
    odom = kinematics->odometry(motion, encoders);

    const TPose2D now = world.robot_pose();
    distance += std::hypot(now.x - pose.x, now.y - pose.y);
    truth.push_back(now);
    odom_path.push_back(compose(odom_path.back(), odom));
    for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
      obstacle_paths[i].push_back(world.obstacle_position(i));
    }
    std::snprintf(buf, sizeof buf, "%d,%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%zu", cycle,
                  frame.time, pose.x, pose.y, pose.phi, frame.odom_dx, frame.odom_dy,
                  frame.odom_dtheta, command.speed, command.turn, world.collisions().size());
    csv << buf;
    if (est) {
      const auto& e = est->estimate;
      std::snprintf(buf, sizeof buf,
                    ",%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.6f,%.6f,%.4f,%.4f,%d,%d,%zu,%d,%d", e.pose.x,
                    e.pose.y, e.pose.phi, score->last_error_xy(), score->last_error_theta(),
                    e.certainty, e.dispersion_xy, e.dispersion_theta, e.grouped, est->match,
                    est->localized ? 1 : 0, est->particles, est->filtered.size(), est->renewed,
                    est->relocalizing ? 1 : 0);
      csv << buf;
      tum_est += tum_line(frame.time, e.pose);
    }
    // One column per beam of every sensor; empty where the sensor did not read this cycle.
    std::size_t next = 0;
    for (const auto& s : sensors) {
      const bool read = next < readings.size() && readings[next].sensor_id == s.id;
      for (int b = 0; b < s.info().beams; ++b) {
        if (read) {
          std::snprintf(buf, sizeof buf, ",%.5f", readings[next++].range);
          csv << buf;
        } else {
          csv << ",";
        }
      }
    }
    csv << "\n";
    tum_true += tum_line(frame.time, pose);
    tum_odom += tum_line(frame.time, odom_path[odom_path.size() - 2]);
    if (progress)
      progress->advance();
  }

  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const TPose2D end = world.robot_pose(), odom_end = odom_path.back();
  Metrics m;
  m["cycles"] = sc.run.cycles;
  m["sim_time_s"] = world.time();
  m["distance_m"] = distance;
  m["collisions"] = static_cast<double>(world.collisions().size());
  m["first_collision_s"] = world.collisions().empty() ? -1.0 : world.collisions().front().time;
  m["mean_speed_mps"] = world.time() > 0 ? distance / world.time() : 0.0;
  m["odometry_final_error_m"] = std::hypot(end.x - odom_end.x, end.y - odom_end.y);
  m["readings_per_cycle"] = static_cast<double>(readings.size());
  m["driver_uses_ground_truth"] = ground_truth_driver ? 1.0 : 0.0;
  if (score) {
    for (const auto& [key, value] : score->metrics())
      m[key] = value;
  }

  nlohmann::json j;
  j["scenario"] = sc.file;
  j["seed"] = seed;
  j["controller"] = controller->name();
  j["metrics"] = m;
  nlohmann::json collisions = nlohmann::json::array();
  for (const auto& c : world.collisions()) {
    collisions.push_back({{"time", c.time}, {"x", c.where.x}, {"y", c.where.y}, {"with", c.with}});
  }
  j["collision_log"] = collisions;
  // Timing is kept apart from the metrics so that metrics.json stays identical across runs.
  std::ostringstream timing;
  timing << "{\"wall_time_s\": " << wall_s << ", \"cycles_per_second\": " << sc.run.cycles / wall_s
         << "}\n";

  hycar::ensure_writable_directory(run_dir);
  hycar::write_all_or_nothing(run_dir, [&](const fs::path& dir) {
    hycar::write_atomically(dir / "config.ini", [&](std::ostream& o) { sc.write(o); });
    hycar::write_atomically(dir / "seed", [&](std::ostream& o) { o << seed << "\n"; });
    hycar::write_atomically(dir / "cycles.csv", [&](std::ostream& o) { o << csv.str(); });
    hycar::write_atomically(dir / "trajectory_true.tum", [&](std::ostream& o) { o << tum_true; });
    hycar::write_atomically(dir / "trajectory_odom.tum", [&](std::ostream& o) { o << tum_odom; });
    if (localizer)
      hycar::write_atomically(dir / "trajectory_est.tum", [&](std::ostream& o) { o << tum_est; });
    hycar::write_atomically(dir / "timing.json", [&](std::ostream& o) { o << timing.str(); });
    draw_figure(dir / "figure.png", env, world, truth, odom_path, estimates, obstacle_paths);
    // Last, so that a run directory with metrics.json is a finished run.
    hycar::write_atomically(dir / "metrics.json", [&](std::ostream& o) { o << j.dump(1) << "\n"; });
  });
  return m;
}

}  // namespace simrob3d
