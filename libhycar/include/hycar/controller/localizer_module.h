#pragma once

#include <map>
#include <memory>
#include <utility>

#include "hycar/controller/board.h"
#include "hycar/controller/module.h"
#include "hycar/core/robot_model.h"
#include "hycar/localizer/localizer.h"

namespace hycar::controller {

// The localizer in the controller: each frame's odometry and readings into the particle filter,
// its state onto the blackboard. Its mounts are the robot's, numbered as RobotModel::mounts, so
// that a filtered reading's sensor id indexes the robot's mounts.
class LocalizerModule final : public Module {
 public:
  // `drawn`: publish a subsample of the particles with every state, for the controller's drawing.
  LocalizerModule(const localizer::LocalizerOptions& options,
                  const localizer::SonarModelOptions& sonar_model, const maps::GridMap& grid,
                  const RobotModel& robot, std::uint64_t seed, bool drawn, Board& board);
  const char* name() const override { return "localizer"; }
  void step(const SensorFrame& frame) override;

 private:
  std::map<std::pair<int, int>, int> mount_of_;  // (sensor, beam) -> mount index
  std::unique_ptr<localizer::Localizer> localizer_;
  blackboard::Slot<LocalizerSlot>::Writer out_;
  std::vector<localizer::RangeReading> readings_;
  Odometry odometry_;  // since the first frame
  bool drawn_;
};

}  // namespace hycar::controller
