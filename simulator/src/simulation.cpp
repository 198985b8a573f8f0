#include "simrob3d/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "hycar/core/input_error.h"
#include "hycar/core/progress.h"
#include "hycar/maps/environment.h"
#include "run_recorder.h"
#include "run_video.h"
#include "simrob3d/clearance.h"
#include "simrob3d/controller_plugin.h"
#include "simrob3d/drawing_log.h"
#include "simrob3d/fault_injector.h"
#include "simrob3d/frame_sink.h"
#include "simrob3d/model_import.h"
#include "simrob3d/range_sensor.h"
#include "simrob3d/rawlog_recorder.h"
#include "simrob3d/robot_info.h"
#include "simrob3d/trajectory_driver.h"
#include "simrob3d/view_module.h"
#include "simrob3d/world.h"
#include "simrob3d/world_builder.h"

namespace simrob3d {
namespace fs = std::filesystem;
using mrpt::math::TPose2D;

namespace {

enum Module : std::uint64_t { kActuators = 1, kEncoders = 2, kSensors = 3, kController = 4 };
static_assert(kController < kFirstObserverModule);
// The faults' generator: an id no observer reaches (they count up from kFirstObserverModule), so
// that adding faults leaves every other module's draws as they were.
constexpr std::uint64_t kFaults = 0xFA0175;

// A kidnap's pose is checked against the world once it is built, before the first cycle.
void check_kidnaps(const Scenario& sc, const World& world) {
  for (const auto& f : sc.faults) {
    if (f.options.type != FaultType::Kidnap)
      continue;
    const std::string problem =
        world.footprint_problem(sc.robot.length, sc.robot.width,
                                {f.options.x, f.options.y, f.options.theta_deg * M_PI / 180}, 0);
    if (!problem.empty())
      throw hycar::InputError({.file = sc.file, .section = "fault." + f.name, .key = "x"}, problem);
  }
}

std::unique_ptr<Controller> make_controller(const Scenario& sc, const World& world,
                                            const RunHooks& hooks) {
  switch (sc.controller.type) {
    case ControllerType::Trajectory:
      return std::make_unique<TrajectoryDriver>(world, sc.trajectory, sc.controller.speed);
    case ControllerType::Plugin:
      return ControllerPlugin::load(sc.resolve(sc.controller.library));
    case ControllerType::Hycar:
      if (!hooks.builtin_controller)
        throw hycar::InputError({.file = sc.file, .section = "controller", .key = "type"},
                                "this program has no built-in HyCAR controller; use type = "
                                "plugin with library = libhycar_controller.so");
      return hooks.builtin_controller();
  }
  throw std::logic_error("simulation: unhandled controller type");
}

// The run's video, if it has one: the simulator's own top-down one, or the 3-D one the host
// program makes.
std::unique_ptr<FrameSink> make_video(VideoMode mode, const FrameSinkContext& context) {
  switch (mode) {
    case VideoMode::Off:
      return nullptr;
    case VideoMode::TopDown:
      return std::make_unique<RunVideo>(context.scenario, context.map.grid, context.sensors);
    case VideoMode::ThreeD:
      return view_module({.file = context.scenario.file, .section = "run", .key = "video"})
          .make_video_3d(context);
  }
  return nullptr;
}

// The live window's obstacle moves as the scenario's own [event.NAME] sections, after the
// scenario's: `hycar run config.ini` then schedules them at the same times, in the same order.
std::string event_sections(const std::vector<ObstacleEvent>& events) {
  std::ostringstream out;
  for (std::size_t i = 0; i < events.size(); ++i) {
    out << "\n";
    event_schema().write(out, events[i], "event.live-" + std::to_string(i + 1));
  }
  return out.str();
}

}  // namespace

Simulation::Metrics Simulation::run(const Scenario& sc, std::uint64_t seed, const fs::path& run_dir,
                                    hycar::Progress* progress, const RunHooks& hooks) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto env = hycar::maps::Environment::build(sc.resolve(sc.world.map), sc.maps, false);
  World world;
  build_world(world, sc, env);
  check_kidnaps(sc, world);

  auto kinematics = Kinematics::create(sc.robot.kinematics_spec());
  const auto sensors = sc.sensors();
  std::vector<SR3_SensorInfo> infos;
  for (const auto& s : sensors)
    infos.push_back(s.info());
  // The run's effective configuration, for config.ini and for a controller that reads it.
  const std::function<void(std::ostream&)> write =
      hooks.write_config ? hooks.write_config : [&sc](std::ostream& o) { sc.write(o); };
  std::ostringstream config;
  write(config);
  const VideoMode video_mode = hooks.video != VideoMode::Off ? hooks.video : sc.run.video;
  const std::unique_ptr<FrameSink> live =
      hooks.live ? hooks.live({sc, env, sensors, world}) : nullptr;
  const std::unique_ptr<FrameSink> drawing_log =
      sc.run.record_drawing ? std::make_unique<DrawingLog>(sc.run.video_period_cycles) : nullptr;
  const bool filmed = video_mode != VideoMode::Off || live || drawing_log;
  const std::unique_ptr<Controller> controller = make_controller(sc, world, hooks);
  controller->start(robot_info(sc, infos, config.str(), module_seed(seed, kController), filmed));
  const std::string telemetry_header = controller->telemetry_header();

  std::mt19937_64 actuators(module_seed(seed, kActuators));
  std::mt19937_64 encoders(module_seed(seed, kEncoders));
  std::mt19937_64 sensing(module_seed(seed, kSensors));
  FaultInjector faults(sc.faults, sensors, module_seed(seed, kFaults));

  std::vector<std::unique_ptr<CycleObserver>> owned;
  if (hooks.observers)
    owned = hooks.observers({env, sensors, seed, progress, telemetry_header});
  std::vector<CycleObserver*> observers;
  if (sc.run.rawlog || hooks.rawlog)
    owned.push_back(std::make_unique<RawlogRecorder>(sensors, sc.robot.encoder_noise));
  for (const auto& o : owned)
    observers.push_back(o.get());

  RunRecorder recorder(sensors, observers, world, sc.obstacles.size(), telemetry_header);
  const std::unique_ptr<FrameSink> video = make_video(video_mode, {sc, env, sensors, world});
  std::vector<ObstacleEvent> live_events;  // what a hand did in the live window
  std::vector<SR3_Reading> readings;
  Motion odom{};
  std::size_t bumps_seen = 0;
  const double dt = sc.run.cycle_time;
  std::string cells;
  double min_clearance =
      footprint_clearance(world, world.robot_pose(), sc.robot.length, sc.robot.width);
  int cycles_run = 0;
  const auto paced_from = std::chrono::steady_clock::now();
  for (int cycle = 0; cycle < sc.run.cycles; ++cycle) {
    if (sc.run.pace == Pace::Realtime)
      std::this_thread::sleep_until(paced_from +
                                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(cycle * dt)));
    if (const auto to = faults.kidnap(cycle))
      world.move_robot(0, *to);
    const TPose2D pose = world.robot_pose();
    readings.clear();
    for (const auto& s : sensors) {
      if (s.reads_at(static_cast<std::uint64_t>(cycle)))
        read_sensor(world, pose, s, sensing, readings);
    }
    faults.readings(cycle, readings);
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
    const std::string telemetry = controller->telemetry();
    const std::string trace = controller->trace();
    // Only for the frames drawn (video, window, drawing.txt): the drawing is large.
    const bool filmed_now = video && video->draws(cycle);
    const bool shown_now = live && live->draws(cycle);
    const bool logged_now = drawing_log && drawing_log->draws(cycle);
    const bool drawn_now = filmed_now || shown_now || logged_now;
    const std::string drawing = drawn_now ? controller->drawing() : "";
    const CycleRecord record{cycle, pose, &frame, command, telemetry, trace, drawing};
    cells.clear();
    for (CycleObserver* o : observers)
      o->observe(record, cells);
    if (!std::isfinite(command.speed) || !std::isfinite(command.turn)) {
      throw ControllerError(controller->name(), static_cast<uint64_t>(cycle), "non-finite command");
    }
    if (drawn_now) {
      FrameDrawing frame_drawing;
      for (const CycleObserver* o : observers)
        o->draw_frame(frame_drawing);
      if (filmed_now)
        video->add(record, world, frame_drawing);
      if (shown_now)
        live->add(record, world, frame_drawing);
      if (logged_now)
        drawing_log->add(record, world, frame_drawing);
    }
    if (live) {
      for (ObstacleEvent e : live->take_events()) {
        e.time = world.time();
        world.schedule(e);
        live_events.push_back(e);
      }
    }
    // The encoders count what the wheels do; a slip or a spin changes only what the robot does.
    const Motion motion = kinematics->advance(command, dt, actuators);
    world.step(faults.motion(cycle, motion), dt);
    odom = faults.odometry(cycle, kinematics->odometry(motion, encoders));
    recorder.record(record, cells, readings, odom, world, trace);
    min_clearance = std::min(min_clearance, footprint_clearance(world, world.robot_pose(),
                                                                sc.robot.length, sc.robot.width));
    ++cycles_run;
    if (progress)
      progress->advance();
    if (sc.run.stop_when_finished && controller->finished())
      break;
  }

  if (live)
    live->finish_into(run_dir);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const TPose2D end = world.robot_pose(), odom_end = recorder.odometry_end();
  Metrics m;
  m["cycles"] = cycles_run;
  m["sim_time_s"] = world.time();
  m["distance_m"] = recorder.distance();
  m["collisions"] = static_cast<double>(world.collisions().size());
  // The contacts the robot drove into, told apart from a moving body driving into the robot.
  m["collisions_by_robot"] = static_cast<double>(
      std::count_if(world.collisions().begin(), world.collisions().end(),
                    [](const Collision& c) { return c.cause == ContactCause::Robot; }));
  // Ground truth: how near the robot's footprint came to a wall or an obstacle.
  m["min_clearance_m"] = min_clearance;
  m["first_collision_s"] = world.collisions().empty() ? -1.0 : world.collisions().front().time;
  m["mean_speed_mps"] = world.time() > 0 ? recorder.distance() / world.time() : 0.0;
  m["odometry_final_error_m"] = std::hypot(end.x - odom_end.x, end.y - odom_end.y);
  m["readings_per_cycle"] = static_cast<double>(readings.size());
  m["driver_uses_ground_truth"] = sc.controller.type == ControllerType::Trajectory ? 1.0 : 0.0;
  for (const CycleObserver* o : observers)
    o->add_metrics(m);
  recorder.write(run_dir, sc, seed, controller->name(), m, wall_s, env, world,
                 config.str() + event_sections(live_events), {video.get(), drawing_log.get()});
  return m;
}

}  // namespace simrob3d
