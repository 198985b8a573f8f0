#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include "hycar/vital/behaviour.h"
#include "hycar/vital/certainty_grid.h"
#include "hycar/vital/shunt_turn.h"

namespace hycar::vital {

// Avoid obstacles (paper §2.1.3, behaviour iii): Borenstein & Koren's Virtual Force Field. The
// sonar readings build a certainty grid around the robot in the odometry frame, so that it keeps
// working while the localizer is lost; every cell of the active window pushes the robot away in
// proportion to certainty / distance², the current target pulls it with a force of constant
// magnitude 1 (without a target or an estimate, a constant pull straight ahead stands in), and
// the robot heads along the resultant.
//
// It engages only when something in the grid comes within `engage_distance` of the footprint, and
// lets go beyond `release_distance`, so that in open space the move-to-target behaviour drives.
//
// VFF weaves in corridors and doorways: the push of either wall flips as the robot crosses the
// middle, and the grid's steps make the resultant jump from one cycle to the next. Borenstein &
// Koren's remedies damp it here: the resultant's direction is low-passed, heading errors inside a
// dead band are not steered at, and the speed falls as the way ahead closes and as the heading
// error grows. Setting `direction_time_constant`, `dead_band` and `heading_slowdown` to 0
// switches the damping off.
//
// Known limit: an obstacle dead centre on the way, square to it, pushes straight back and gives
// no side to turn to (VFF's trap); noise breaks the tie on a real robot, and the stop behaviour
// halts it if nothing does. The constants below were tuned in the toy world of the unit tests
// (tests/unit/support/toy_world.h) with the paper's robot; the figures quoted come from there.
class AvoidObstaclesBehaviour final : public Behaviour {
 public:
  struct Options {
    CertaintyGrid::Options grid;
    // Every this many cycles all cells lose one unit, so that what odometry drift has smeared
    // fades: at a cycle of 0.1 s a full cell unconfirmed is gone after 15 s (1.5 m of driving
    // at cruise), long after it has left the active window. 0: no ageing.
    int age_cycles = 10;
    // The push of one fully certain cell 1 m from the centre, in units of the pull: such a cell
    // 10 cm away pushes as hard as the target pulls. At 0.005 the car met boxes 5-10 mm off its
    // line, felt too late; at 0.014 the stiffer corridor walls made the weave a third worse.
    double repulsion_scale = 0.01;
    // A cell's push is weighted by the cosine of its bearing from the heading, down to this
    // weight abeam and behind: what the robot is passing matters less than what it drives at.
    // At 1 (plain VFF) the jambs turned the robot away in 7 of 32 doorway runs (gaps of 15 to
    // 20 cm); the cost is that it runs closer to side walls.
    double side_weight = 0.5;
    double forward_pull = 1.0;  // without a target or an estimate, the pull straight ahead
    // The push against the pull is cut so that the resultant keeps this fraction of the pull:
    // plain VFF turns back from a doorway whose wall pushes harder than the target pulls. At 0
    // the jambs' small sideways difference alone sets the heading in a doorway, and the robot
    // weaved through it (three times as many swings for the differential robot); at 0.3 the
    // car met a box 5 mm off its line. The cost: facing the target, it never turns back from a
    // dead end by itself; that is the go-back behaviour's and the planner's job.
    double min_progress = 0.2;
    // m from the footprint. At 8 or 10 cm the car was too close to a box to turn off it. The
    // release lies beyond, so that it and the move-to-target behaviour do not take turns every
    // cycle at the edge; the cost is that in anything narrower than about 40 cm VFF, not
    // move-to-target, is driving.
    //
    // The cells that push lie within release_distance of the circle round the footprint
    // (window_radius below): every cell that can hold the behaviour engaged pushes, whatever
    // the robot's size. For the car that is 25 cm around the centre, about 3 robot lengths: it
    // (8.8 cm turning radius) must feel a box some 15-20 cm before it to get round it; a 20 cm
    // window let it meet a box 5 mm off its line, while farther cells mostly add walls it will
    // never reach.
    double engage_distance = 0.15;
    double release_distance = 0.20;
    double cruise_speed = 0.1;  // m/s, capped at the robot's max_speed
    // Speed falls linearly as the nearest cell in the lane ahead comes within `slow_gap` of the
    // footprint, and with the heading error (below), never under `min_speed_fraction` of cruise:
    // an Ackermann robot must roll to turn at all, and the stop behaviour guards the last cm.
    double slow_gap = 0.10;
    double min_speed_fraction = 0.2;
    // Ackermann: pure pursuit of the point this far along the resultant, a steering gain of
    // 2 wheelbase / lookahead = 1 at small angles.
    // At 8 cm the corridor weave was 40% more frequent; at 20 cm the car met a box 5 mm off.
    double lookahead = 0.12;  // m
    double turn_gain = 2.0;   // differential: rad/s per rad of heading error
    // Damping. The resultant's direction, held in the odometry frame so that the robot's own
    // turning is not filtered, follows the raw one with this time constant: 3 cycles, which
    // smooths the grid's cycle-to-cycle steps. The cost is lag, 3 cm of driving at cruise
    // before a new obstacle has its full effect; at 0.6 s the car met a box 5 mm off its line.
    double direction_time_constant = 0.3;  // s
    // Heading errors up to this are not steered at, and larger ones lose it, so that the
    // steering does not answer every flicker of the grid: without it the corridor weave is
    // twice as frequent, with half of it (0.04) 40% more. The cost: a standing heading error
    // of up to 4.6 degrees.
    double dead_band = 0.08;  // rad
    // Speed scales by 1 - heading_slowdown * (1 - cos heading error): half speed at 60 degrees
    // for 1, so that big swings of the resultant are ridden slowly.
    double heading_slowdown = 1.0;
    // Ackermann: with the resultant behind, legs of this length turn the robot round where it
    // stands (ShuntTurn) instead of circling at full lock; 0: circle.
    double shunt_leg = 0.04;  // m
  };

  // The certainty grid keeps at least the window round `robot`'s footprint.
  AvoidObstaclesBehaviour(const Options& options, const RobotModel& robot);
  // m around the centre: the cells that push and that engage the behaviour.
  static double window_radius(const Options& options, const RobotModel& robot);
  BehaviourKind kind() const override { return BehaviourKind::AvoidObstacles; }
  Proposal propose(const SensorFrame& frame, const VitalContext& context) override;

 private:
  struct Field {
    mrpt::math::TPoint2D repulsion;  // robot frame
    double nearest = 0;              // m from the footprint to the nearest cell
    double nearest_ahead = 0;        // the same, for cells in the lane ahead
  };

  void integrate(const Odometry& odometry);
  void update_grid(const SensorFrame& frame, const RobotModel& robot);
  double bearing_weight(const mrpt::math::TPoint2D& local, double distance) const;
  Field field(const RobotModel& robot) const;
  mrpt::math::TPoint2D pull(const VitalContext& context) const;
  mrpt::math::TPoint2D resultant(const mrpt::math::TPoint2D& pull,
                                 const mrpt::math::TPoint2D& push) const;
  double filtered_heading(const mrpt::math::TPoint2D& resultant, const RobotModel& robot);
  Command command(double heading, const Field& field, const RobotModel& robot) const;

  Options options_;
  double window_radius_;
  CertaintyGrid grid_;
  mrpt::math::TPose2D odometry_pose_{0, 0, 0};  // the robot in the odometry frame
  int cycles_to_age_ = 0;
  bool engaged_ = false;
  bool has_direction_ = false;
  double direction_ = 0;  // filtered resultant direction, odometry frame, rad
  ShuntTurn shunt_;
};

}  // namespace hycar::vital
