#pragma once

#include <memory>

#include "hycar/controller/board.h"
#include "hycar/controller/module.h"
#include "hycar/deliberative/global_planner.h"

namespace hycar::controller {

// The deliberative layer (paper §2.1.5): answers each re-plan request with a plan from the
// request's start to its goal, around the overlay's obstacles as they stand. A start that has
// drifted into the configuration space's margin (the robot brushing a wall) is moved to the
// nearest passable cell first, or no planner would leave it.
class DeliberativeModule final : public Module {
 public:
  DeliberativeModule(const deliberative::PlannerOptions& options,
                     std::shared_ptr<const deliberative::PlanningMap> map, Board& board);
  const char* name() const override { return "deliberative"; }
  void step(const SensorFrame& frame) override;

 private:
  std::shared_ptr<const deliberative::PlanningMap> map_;
  std::unique_ptr<deliberative::GlobalPlanner> planner_;
  const Board& board_;
  blackboard::Slot<PlanSlot>::Writer out_;
  std::uint64_t answered_ = 0;
};

}  // namespace hycar::controller
