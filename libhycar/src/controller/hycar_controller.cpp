#include "hycar/controller/hycar_controller.h"

#include <cstdio>

#include "hycar/controller/deliberative_module.h"
#include "hycar/controller/functional_module.h"
#include "hycar/controller/localizer_module.h"
#include "hycar/controller/overlay_trace.h"
#include "hycar/controller/scheduler.h"
#include "hycar/controller/vital_module.h"
#include "hycar/core/input_error.h"
#include "hycar/core/module_seed.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/functional/mission.h"
#include "hycar/maps/environment.h"

namespace hycar::controller {

namespace {

enum Stream : std::uint64_t { kLocalizerStream = 1, kVitalStream = 2 };

std::string behaviour_list(const std::vector<vital::BehaviourKind>& kinds) {
  std::string s;
  for (const auto k : kinds) {
    if (!s.empty())
      s += '+';
    s += vital::to_string(k);
  }
  return s.empty() ? "none" : s;
}

std::string winner_name(const CommandSlot& c) {
  if (c.winner)
    return vital::to_string(*c.winner);
  return c.blend ? "blend" : "none";
}

}  // namespace

HycarController::HycarController(const RobotModel& robot, HycarConfig config, std::uint64_t seed,
                                 bool drawn)
    : config_(std::move(config)),
      mounts_(robot.mounts),
      board_(Scheduler::visibility(config_.hycar.timing)) {
  env_ = std::make_shared<const maps::Environment>(
      maps::Environment::build(config_.map, config_.maps, true));
  map_ = std::make_shared<const deliberative::PlanningMap>(env_);
  auto goals = functional::resolve_goals(*map_, config_.mission, config_.name);
  // From a known start, a goal behind doorways narrower than the robot is refused at once.
  if (config_.mission.init == functional::MissionInit::Known &&
      !config_.localizer.init_pose.empty()) {
    const auto start = config_.localizer.initial_pose();
    functional::check_reachable(*map_, {start.x, start.y}, goals, config_.mission,
                                config_.maps.grid.robot_radius, config_.name);
  }
  // An option only the map can refute (an initial pose in a wall) still names the configuration.
  try {
    localizer_ =
        std::make_unique<LocalizerModule>(config_.localizer, config_.sonar_model, env_->grid, robot,
                                          module_seed(seed, kLocalizerStream), drawn, board_);
  } catch (const InputError& e) {
    throw e.in_file(config_.name);
  }
  vital_ =
      std::make_unique<VitalModule>(config_.vital, robot, module_seed(seed, kVitalStream), board_);
  functional_ =
      std::make_unique<FunctionalModule>(config_.functional, config_.mission, std::move(goals),
                                         robot, config_.vital.target_speed, map_, board_);
  deliberative_ = std::make_unique<DeliberativeModule>(config_.planner, map_, board_);
  scheduler_ = Scheduler::create(
      config_.hycar, {localizer_.get(), vital_.get(), functional_.get(), deliberative_.get()},
      [this] { board_.commit(); });
}

HycarController::~HycarController() = default;

Command HycarController::step(const SensorFrame& frame) {
  scheduler_->run_cycle(frame);
  last_cycle_ = frame.cycle;
  record_trace(frame.cycle);
  const auto command = board_.command.read();
  return command ? command->command : Command{};
}

bool HycarController::finished() const {
  const auto seq = board_.sequencer.read();
  return seq && seq->sequencer.state == functional::SequencerState::Finished;
}

ControllerDrawing HycarController::drawing() const {
  ControllerDrawing drawing;
  const auto loc = board_.localizer.read();
  if (!loc)
    return drawing;
  drawing.particles = loc->particles;
  // In real time the localizer may not have taken the last frame yet: its decisions are then
  // about readings the picture of this frame does not show.
  if (loc.cycle != last_cycle_)
    return drawing;
  for (const auto& f : loc->state.filtered) {
    const SensorMount& m = mounts_.at(static_cast<std::size_t>(f.sensor_id));
    drawing.left_out.emplace_back(m.sensor, m.beam);
  }
  return drawing;
}

std::vector<std::pair<std::string, double>> HycarController::module_seconds() const {
  const std::vector<double> busy = scheduler_->busy_seconds();
  const Module* modules[] = {localizer_.get(), vital_.get(), functional_.get(),
                             deliberative_.get()};
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t i = 0; i < busy.size(); ++i)
    out.emplace_back(modules[i]->name(), busy[i]);
  return out;
}

std::string HycarController::telemetry_header() {
  return "state,active,command_by,target_x,target_y,waypoint,plan_id,replans,overlay_cells,goal,"
         "goals_reached,est_x,est_y,est_theta,certainty,dispersion_xy,dispersion_theta,grouped,"
         "localized,relocalizing,particles";
}

std::string HycarController::telemetry() const {
  const auto seq = board_.sequencer.read();
  const auto loc = board_.localizer.read();
  const auto cmd = board_.command.read();
  const auto overlay = board_.overlay.read();
  std::string cells;
  char buf[160];
  if (seq) {
    const auto& s = seq->sequencer;
    const double tx = seq->target ? seq->target->x : 0, ty = seq->target ? seq->target->y : 0;
    std::snprintf(buf, sizeof buf, "%s,%s,%s,%.4f,%.4f,%d,%llu,%d,", functional::to_string(s.state),
                  behaviour_list(seq->active).c_str(), cmd ? winner_name(*cmd).c_str() : "none", tx,
                  ty, seq->waypoint, static_cast<unsigned long long>(seq->plan_id), s.replans);
    cells += buf;
  } else {
    cells += "starting,stop,none,0.0000,0.0000,0,0,0,";
  }
  const std::size_t obstacle_cells =
      overlay && overlay->overlay ? overlay->overlay->obstacle_cell_count() : 0;
  std::snprintf(buf, sizeof buf, "%zu,%d,%d,", obstacle_cells, seq ? seq->sequencer.goal : 0,
                seq ? seq->sequencer.reached : 0);
  cells += buf;
  if (loc) {
    const auto& e = loc->state.estimate;
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f,%.4f,%.6f,%.6f,%.4f,%d,%d,%d", e.pose.x,
                  e.pose.y, e.pose.phi, e.certainty, e.dispersion_xy, e.dispersion_theta, e.grouped,
                  loc->state.localized ? 1 : 0, loc->state.relocalizing ? 1 : 0,
                  loc->state.particles);
    cells += buf;
  } else {
    cells += "0,0,0,0,0,0,0,0,0,0";
  }
  return cells;
}

void HycarController::record_trace(std::uint64_t cycle) {
  trace_.clear();
  char buf[200];
  const auto line = [&](int slot, const char* name, std::uint64_t version,
                        const std::string& what) {
    if (version == seen_[slot])
      return;
    seen_[slot] = version;
    std::snprintf(buf, sizeof buf, "%llu,%s,%llu,", static_cast<unsigned long long>(cycle), name,
                  static_cast<unsigned long long>(version));
    trace_ += buf;
    trace_ += what;
    trace_ += "\n";
  };
  if (const auto s = board_.sequencer.read()) {
    std::snprintf(buf, sizeof buf, "%s goal %d %s", functional::to_string(s->sequencer.state),
                  s->sequencer.goal, behaviour_list(s->active).c_str());
    line(1, "sequencer", s.version, buf);
  }
  if (const auto r = board_.plan_request.read()) {
    std::snprintf(buf, sizeof buf, "request %llu from %.3f %.3f to %.3f %.3f",
                  static_cast<unsigned long long>(r->id), r->start.x, r->start.y, r->goal.x,
                  r->goal.y);
    line(2, "plan_request", r.version, buf);
  }
  if (const auto p = board_.plan.read()) {
    std::snprintf(buf, sizeof buf, "answer %llu %s %zu waypoints %.3f m via",
                  static_cast<unsigned long long>(p->request_id), p->path.found ? "found" : "none",
                  p->path.waypoints.size(), p->path.length_m);
    std::string what = buf;
    for (const auto& w : p->path.waypoints) {
      std::snprintf(buf, sizeof buf, " %.3f %.3f;", w.x, w.y);
      what += buf;
    }
    line(3, "plan", p.version, what);
  }
  // What entered and left the overlay since the version traced last, not every cell again.
  if (const auto o = board_.overlay.read(); o && o->overlay && o.version != seen_[4]) {
    line(4, "overlay", o.version, overlay_trace(traced_overlay_.get(), *o->overlay));
    traced_overlay_ = o->overlay;
  }
  if (const auto c = board_.command.read()) {
    std::snprintf(buf, sizeof buf, "%.4f %.4f by %s", c->command.speed, c->command.turn,
                  winner_name(*c).c_str());
    line(6, "command", c.version, buf);
  }
}

}  // namespace hycar::controller
