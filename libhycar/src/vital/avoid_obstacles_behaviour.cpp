#include "hycar/vital/avoid_obstacles_behaviour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace hycar::vital {
namespace {

using mrpt::math::TPoint2D;

double wrap(double angle) {
  return std::remainder(angle, 2 * std::numbers::pi);
}

TPoint2D rotated(const TPoint2D& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// Distance from a point in the robot frame to the footprint rectangle (0 inside it).
double clearance(const TPoint2D& p, const RobotModel& robot) {
  const double dx = std::max(std::abs(p.x) - robot.length / 2, 0.0);
  const double dy = std::max(std::abs(p.y) - robot.width / 2, 0.0);
  return std::hypot(dx, dy);
}

// A heading error less the dead band, keeping its sign: steering stays continuous at the band's
// edge instead of jumping, so the band itself cannot start a weave.
double outside_band(double heading, double band) {
  return std::copysign(std::max(std::abs(heading) - band, 0.0), heading);
}

// The grid's options, with enough cells that none within `radius` of the centre falls out of
// reach (CertaintyGrid keeps half its side less one either side of the centre's cell).
CertaintyGrid::Options holding(CertaintyGrid::Options grid, double radius) {
  const int reach = static_cast<int>(std::ceil(radius / grid.cell_size));
  grid.cells = std::max(grid.cells, 2 * (reach + 1));
  return grid;
}

}  // namespace

AvoidObstaclesBehaviour::AvoidObstaclesBehaviour(const Options& options, const RobotModel& robot)
    : options_(options),
      window_radius_(window_radius(options, robot)),
      grid_(holding(options.grid, window_radius_)),
      shunt_(options.shunt_leg) {}

double AvoidObstaclesBehaviour::window_radius(const Options& options, const RobotModel& robot) {
  return std::hypot(robot.length / 2, robot.width / 2) + options.release_distance;
}

void AvoidObstaclesBehaviour::integrate(const Odometry& odometry) {
  const TPoint2D step = rotated({odometry.dx, odometry.dy}, odometry_pose_.phi);
  odometry_pose_.x += step.x;
  odometry_pose_.y += step.y;
  odometry_pose_.phi = wrap(odometry_pose_.phi + odometry.dtheta);
}

void AvoidObstaclesBehaviour::update_grid(const SensorFrame& frame, const RobotModel& robot) {
  grid_.centre_on({odometry_pose_.x, odometry_pose_.y});
  if (options_.age_cycles > 0 && --cycles_to_age_ <= 0) {
    grid_.age();
    cycles_to_age_ = options_.age_cycles;
  }
  // Every reading clears its axis before any echo is entered, so that the result does not
  // depend on the order of the sonars: an echo is evidence at one cell, a pass only that the
  // axis was free, and where the two meet the echo wins.
  std::vector<TPoint2D> echoes;
  for (const RangeReading& r : frame.readings) {
    const SensorMount* m = robot.mount(r.sensor, r.beam);
    if (m == nullptr || !std::isfinite(r.range))
      continue;
    const TPoint2D from =
        TPoint2D{odometry_pose_.x, odometry_pose_.y} + rotated({m->x, m->y}, odometry_pose_.phi);
    const double axis = odometry_pose_.phi + m->theta;
    const double range = std::clamp(r.range, m->min_range, m->max_range);
    grid_.clear_ray(from, axis, range);
    if (r.range < m->max_range)
      echoes.push_back(from + TPoint2D{range * std::cos(axis), range * std::sin(axis)});
  }
  for (const TPoint2D& at : echoes)
    grid_.add_echo(at);
}

// Full weight for a cell dead ahead, `side_weight` abeam and behind.
double AvoidObstaclesBehaviour::bearing_weight(const TPoint2D& local, double distance) const {
  const double ahead = std::max(local.x / distance, 0.0);  // cosine of the cell's bearing
  return options_.side_weight + (1 - options_.side_weight) * ahead;
}

AvoidObstaclesBehaviour::Field AvoidObstaclesBehaviour::field(const RobotModel& robot) const {
  Field f;
  f.nearest = f.nearest_ahead = std::numeric_limits<double>::infinity();
  const TPoint2D centre{odometry_pose_.x, odometry_pose_.y};
  // Below one cell the distance says nothing more (the cell's own size blurs it), and the
  // floor keeps the push finite.
  const double floor = options_.grid.cell_size;
  TPoint2D push{0, 0};
  grid_.for_each_within(centre, window_radius_, [&](const TPoint2D& cell, double c) {
    const TPoint2D away = centre - cell;
    const TPoint2D local = rotated(cell - centre, -odometry_pose_.phi);
    const double d = std::max(std::hypot(away.x, away.y), floor);
    push += away * (options_.repulsion_scale * c * bearing_weight(local, d) / (d * d * d));
    const double gap = clearance(local, robot);
    f.nearest = std::min(f.nearest, gap);
    // Ahead: in the lane the footprint sweeps driving straight on, a cell wide either side.
    if (local.x > 0 && std::abs(local.y) <= robot.width / 2 + options_.grid.cell_size)
      f.nearest_ahead = std::min(f.nearest_ahead, gap);
  });
  f.repulsion = rotated(push, -odometry_pose_.phi);
  return f;
}

// Unit pull towards the target, in the robot frame.
TPoint2D AvoidObstaclesBehaviour::pull(const VitalContext& context) const {
  if (!context.pose || !context.target)
    return {options_.forward_pull, 0};
  const auto& pose = *context.pose;
  const TPoint2D to = rotated(*context.target - TPoint2D{pose.x, pose.y}, -pose.phi);
  const double d = std::hypot(to.x, to.y);
  if (!(d > 0))
    return {0, 0};
  return to * (1 / d);
}

// Pull plus push, with the push's share against the pull cut where it would leave less than
// `min_progress` of the pull: what is left of it sideways still steers.
TPoint2D AvoidObstaclesBehaviour::resultant(const TPoint2D& pull, const TPoint2D& push) const {
  const double strength = std::hypot(pull.x, pull.y);
  if (!(strength > 0))
    return push;
  const TPoint2D along = pull * (1 / strength);
  const TPoint2D sum = pull + push;
  const double progress = sum.x * along.x + sum.y * along.y;
  const double floor = options_.min_progress * strength;
  return progress >= floor ? sum : sum + along * (floor - progress);
}

// The low-passed direction of the resultant, relative to the robot's heading. A zero resultant
// has no direction: the last one holds.
double AvoidObstaclesBehaviour::filtered_heading(const TPoint2D& resultant,
                                                 const RobotModel& robot) {
  if (resultant.x != 0 || resultant.y != 0) {
    const double raw = wrap(std::atan2(resultant.y, resultant.x) + odometry_pose_.phi);
    // Without a known cycle time there is nothing to scale the filter by: it passes through.
    const bool filtering = options_.direction_time_constant > 0 && robot.cycle_time > 0;
    const double alpha =
        filtering ? 1 - std::exp(-robot.cycle_time / options_.direction_time_constant) : 1.0;
    direction_ = has_direction_ ? wrap(direction_ + alpha * wrap(raw - direction_)) : raw;
    has_direction_ = true;
  }
  return wrap(direction_ - odometry_pose_.phi);
}

Command AvoidObstaclesBehaviour::command(double heading, const Field& field,
                                         const RobotModel& robot) const {
  const double cruise = std::min(options_.cruise_speed, robot.max_speed);
  const double open = std::clamp(field.nearest_ahead / options_.slow_gap, 0.0, 1.0);
  const double aligned = std::max(1 - options_.heading_slowdown * (1 - std::cos(heading)), 0.0);
  const double speed = cruise * std::max(options_.min_speed_fraction, open * aligned);
  const double steer = outside_band(heading, options_.dead_band);
  const bool behind = std::abs(heading) >= std::numbers::pi / 2;
  if (robot.drive == Drive::Differential) {
    // A resultant behind: turn on the spot first, as the move-to-target behaviour does.
    return {behind ? 0.0 : speed,
            std::clamp(options_.turn_gain * steer, -robot.max_turn, robot.max_turn)};
  }
  // Pure pursuit of the point `lookahead` along the resultant; behind the robot, full lock.
  const double angle = behind
                           ? std::copysign(robot.max_turn, heading)
                           : std::atan(robot.wheelbase * 2 * std::sin(steer) / options_.lookahead);
  return {speed, std::clamp(angle, -robot.max_turn, robot.max_turn)};
}

Proposal AvoidObstaclesBehaviour::propose(const SensorFrame& frame, const VitalContext& context) {
  const RobotModel& robot = context.robot;
  integrate(frame.odometry);
  update_grid(frame, robot);
  const Field f = field(robot);
  engaged_ = f.nearest < (engaged_ ? options_.release_distance : options_.engage_distance);
  const double heading = filtered_heading(resultant(pull(context), f.repulsion), robot);
  if (!engaged_) {
    shunt_.reset();
    return {};
  }
  Proposal p;
  p.engaged = true;
  p.command = command(heading, f, robot);
  if (robot.drive == Drive::Ackermann && shunt_.needed(heading))
    p.command = shunt_.command(heading, std::abs(p.command.speed), robot, frame.odometry);
  else
    shunt_.reset();
  return p;
}

}  // namespace hycar::vital
