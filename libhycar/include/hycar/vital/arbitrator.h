#pragma once

#include <memory>
#include <vector>

#include "hycar/core/command.h"
#include "hycar/vital/behaviour.h"

namespace hycar::vital {

enum class FusionRule { Priority, WeightedSum };

// What the arbitrator decided: the command, and whose it is, for the run's records.
struct Arbitration {
  static constexpr int kNone = -1;   // nothing engaged: the robot stands still
  static constexpr int kBlend = -2;  // several engaged proposals fused
  Command command;
  int winner = kNone;  // index into the proposals
  Command wanted;      // what the behaviours asked for, before a veto
};

// The vital layer's arbitrator (paper §2.1.3): the only module that commands the actuators. It
// takes the proposals of the behaviours the sequencer has activated, in priority order, and
// fuses the others by its rule. An engaged veto (the stop behaviour) wins over a command that
// makes a motion it forbids; with nothing engaged the robot stands still.
class Arbitrator {
 public:
  virtual ~Arbitrator() = default;
  virtual FusionRule rule() const = 0;
  virtual Arbitration decide(const std::vector<Proposal>& in_priority_order) const = 0;
  Command arbitrate(const std::vector<Proposal>& in_priority_order) const {
    return decide(in_priority_order).command;
  }

  static std::unique_ptr<Arbitrator> create(FusionRule rule);
};

}  // namespace hycar::vital
