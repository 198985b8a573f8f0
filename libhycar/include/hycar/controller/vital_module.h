#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "hycar/controller/board.h"
#include "hycar/controller/module.h"
#include "hycar/core/robot_model.h"
#include "hycar/vital/arbitrator.h"
#include "hycar/vital/vital_options.h"

namespace hycar::controller {

// The vital layer (paper §2.1.3): the behaviours the sequencer has activated react to this
// cycle's frame, and the arbitrator, the only module that commands the actuators, fuses them.
// It reads the localizer's last estimate advanced by the odometry since that estimate's frame, so
// that it steers from where the robot is now rather than a cycle (or, free-running, a few frames)
// ago.
class VitalModule final : public Module {
 public:
  VitalModule(const vital::VitalOptions& options, const RobotModel& robot, std::uint64_t seed,
              Board& board);
  const char* name() const override { return "vital"; }
  void step(const SensorFrame& frame) override;

 private:
  bool active(vital::BehaviourKind kind, const SequencerSlot* sequencer) const;

  RobotModel robot_;
  std::vector<vital::BehaviourKind> kinds_;  // priority order
  std::vector<std::unique_ptr<vital::Behaviour>> behaviours_;
  std::unique_ptr<vital::Arbitrator> arbitrator_;
  const Board& board_;
  blackboard::Slot<ProposalsSlot>::Writer proposals_out_;
  blackboard::Slot<CommandSlot>::Writer command_out_;
  Command command_;
  Command wanted_;     // what the behaviours asked for last cycle, before a veto
  Odometry odometry_;  // since the first frame
  std::optional<std::uint64_t> previous_cycle_;  // the frame of the last step
};

}  // namespace hycar::controller
