#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <memory>
#include <optional>

#include "hycar/core/command.h"
#include "hycar/core/robot_model.h"
#include "hycar/core/sensor_frame.h"
#include "hycar/vital/footprint_sweep.h"

namespace hycar::vital {

enum class BehaviourKind { Stop, Wander, AvoidObstacles, MoveToTarget, GoBack };

// Which motions a safety veto forbids outright (None: only what its sweep forbids).
enum class Motion { None, Any, Forward, Reverse };

// What one elementary behaviour would do this cycle (paper §2.1.3). A behaviour that is not
// engaged has nothing to say (stop, with nothing in the way); `veto` marks a safety behaviour
// whose command overrides any command that would make a motion it forbids (`vetoes`): with a
// wall ahead the robot may still back away from it. A veto's `sweep`, when it has one, also
// narrows any command that would swing the robot's outline into an echo beside it.
struct Proposal {
  bool engaged = false;
  bool veto = false;
  Motion vetoes = Motion::Any;
  Command command;
  double weight = 1;
  std::shared_ptr<const FootprintSweep> sweep;
};

// What a behaviour may use besides the sensor frame: the robot, the command sent last cycle,
// from the blackboard the localizer's estimate and the functional layer's current target, and
// what the behaviours wanted last cycle before a veto overrode it.
struct VitalContext {
  const RobotModel& robot;
  Command last_command;
  std::optional<mrpt::math::TPose2D> pose;
  std::optional<mrpt::math::TPoint2D> target;
  Command last_wanted = {};
};

// One elementary behaviour of the vital layer: a sensory-motor reaction, from the frame to a
// proposed command. Behaviours keep what they need between cycles, so one instance serves one
// robot.
class Behaviour {
 public:
  virtual ~Behaviour() = default;
  virtual BehaviourKind kind() const = 0;
  virtual Proposal propose(const SensorFrame& frame, const VitalContext& context) = 0;
};

}  // namespace hycar::vital
