#pragma once

#include <memory>
#include <vector>

#include "hycar/core/command.h"
#include "hycar/vital/behaviour.h"

namespace hycar::vital {

enum class FusionRule { Priority, WeightedSum };

// The vital layer's arbitrator (paper §2.1.3): the only module that commands the actuators. It
// takes the proposals of the behaviours the sequencer has activated, in priority order, and
// fuses them by its rule. An engaged veto (the stop behaviour) always wins; with nothing
// engaged the robot stands still.
class Arbitrator {
 public:
  virtual ~Arbitrator() = default;
  virtual FusionRule rule() const = 0;
  virtual Command arbitrate(const std::vector<Proposal>& in_priority_order) const = 0;

  static std::unique_ptr<Arbitrator> create(FusionRule rule);
};

}  // namespace hycar::vital
