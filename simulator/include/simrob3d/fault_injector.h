#pragma once

#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <vector>

#include "simrob3d/controller_api.h"
#include "simrob3d/fault.h"
#include "simrob3d/kinematics.h"
#include "simrob3d/range_sensor.h"

namespace simrob3d {

// Applies a run's faults, cycle by cycle, to what the robot senses, to how it moves and to
// where it is. The simulator calls it at each stage of a cycle; with no fault it changes
// nothing and draws nothing, so a run without faults is the run it always was.
class FaultInjector {
 public:
  // Spikes draw from their own generator, seeded from `seed`, so that the faults leave the
  // sensors' and actuators' draws as they were.
  FaultInjector(std::vector<FaultSpec> faults, const std::vector<RangeSensorSpec>& sensors,
                std::uint64_t seed);

  // The readings the controller gets at `cycle` in place of those the sensors took.
  void readings(int cycle, std::vector<SR3_Reading>& readings);
  // The motion the robot really makes when the kinematics would make `motion`.
  Motion motion(int cycle, const Motion& motion) const;
  // What the encoders report at `cycle` when they would report `odometry`.
  Motion odometry(int cycle, const Motion& odometry) const;
  // Where a kidnap carries the robot at the start of `cycle`, if one does.
  std::optional<mrpt::math::TPose2D> kidnap(int cycle) const;

  const std::vector<FaultSpec>& faults() const { return faults_; }

 private:
  const RangeSensorSpec* sensor(int id) const;
  void delay(int cycle, std::vector<SR3_Reading>& readings);

  std::vector<FaultSpec> faults_;
  const std::vector<RangeSensorSpec>& sensors_;
  std::mt19937_64 spikes_;
  // The readings of the last cycles, newest last, as the sensors took them: what a delayed
  // frame delivers. Kept only when some fault delays frames.
  std::deque<std::vector<SR3_Reading>> history_;
  std::size_t history_length_ = 0;
};

}  // namespace simrob3d
