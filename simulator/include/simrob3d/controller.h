#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "simrob3d/controller_api.h"

namespace simrob3d {

// What drives a robot: a plug-in behind the C ABI, or a built-in such as the trajectory driver.
// The host sees only this, so the run loop does not care which one it has (Nav2's habit of one
// small interface per replaceable capability).
class Controller {
 public:
  virtual ~Controller() = default;

  // Called once before the first step; the robot description is only valid during the call.
  virtual void start(const SR3_RobotInfo& robot) = 0;
  // One Get_Sensors / Send_Command cycle. Throws ControllerError when the controller fails.
  virtual SR3_Command step(const SR3_SensorFrame& frame) = 0;
  // For messages and run records.
  virtual std::string name() const = 0;

  // What the controller reports of itself (ABI version 3), for the run's records: its columns,
  // comma-separated, fixed once started; the last step's cells; the last step's trace lines.
  // Empty for a controller that reports nothing.
  virtual std::string telemetry_header() const { return {}; }
  virtual std::string telemetry() const { return {}; }
  virtual std::string trace() const { return {}; }
  // Whether the controller's task is over (ABI version 4), after the last step; a controller
  // that does not say is never finished and runs its scenario's cycles.
  virtual bool finished() const { return false; }
  // What the controller would show of itself in a picture of the last step (ABI version 5), for
  // the run's video only: asked after the steps the video draws, of a controller started with
  // SR3_RobotInfo.drawn set. Empty for a controller that shows nothing.
  virtual std::string drawing() const { return {}; }
};

// A controller that fails while the run goes on. This is not bad user input: the scenario was
// valid, the code driving the robot broke, so it is kept apart from hycar::InputError.
class ControllerError : public std::runtime_error {
 public:
  ControllerError(const std::string& controller, std::uint64_t cycle, const std::string& reason)
      : std::runtime_error("controller " + controller + " failed at cycle " +
                           std::to_string(cycle) + " (" + reason + ")"),
        cycle_(cycle) {}

  std::uint64_t cycle() const noexcept { return cycle_; }

 private:
  std::uint64_t cycle_;
};

}  // namespace simrob3d
