#pragma once

#include <memory>
#include <vector>

#include "hycar/controller/board.h"
#include "hycar/controller/module.h"
#include "hycar/core/robot_model.h"
#include "hycar/functional/functional_options.h"
#include "hycar/functional/map_updater.h"
#include "hycar/functional/plan_monitor.h"
#include "hycar/functional/sequencer.h"

namespace hycar::deliberative {
class PlanningMap;
}

namespace hycar::controller {

// The functional layer (paper §2.1.4): the map updater turns the readings the localizer's
// distance filter left out into the obstacle overlay, the sequencer decides what the robot is
// doing and which behaviours may act, the plan monitor follows the plan and hands the vital
// layer its near target, and re-plans are asked of the deliberative layer through the
// blackboard.
class FunctionalModule final : public Module {
 public:
  FunctionalModule(const functional::FunctionalOptions& options,
                   const functional::MissionOptions& mission,
                   std::vector<mrpt::math::TPoint2D> goals, const RobotModel& robot, double cruise,
                   std::shared_ptr<const deliberative::PlanningMap> map, Board& board);
  const char* name() const override { return "functional"; }
  void step(const SensorFrame& frame) override;

 private:
  // Takes the plan answering the last request, once; true when one arrived this cycle.
  bool adopt_plan(const PlanSlot* plan, double time, bool& found);
  void request_plan(const mrpt::math::TPose2D& pose, std::uint64_t cycle);
  // The localizer's latest update into the overlay, once per update.
  void update_overlay(const blackboard::Snapshot<LocalizerSlot>& localizer, double time,
                      std::uint64_t cycle);

  std::vector<mrpt::math::TPoint2D> goals_;
  RobotModel robot_;
  std::shared_ptr<const deliberative::PlanningMap> map_;
  functional::MapUpdater updater_;
  functional::Sequencer sequencer_;
  functional::PlanMonitor monitor_;
  const Board& board_;
  blackboard::Slot<SequencerSlot>::Writer sequencer_out_;
  blackboard::Slot<PlanRequestSlot>::Writer request_out_;
  blackboard::Slot<OverlaySlot>::Writer overlay_out_;
  std::uint64_t overlay_from_ = 0;  // the localizer update the overlay has taken in
  std::uint64_t overlay_version_ = 0;
  int relocalizations_ = 0;      // the localizer's count as of the last update taken in
  bool relocalized_ = false;     // that update started global localization over
  std::uint64_t requested_ = 0;  // id of the last plan request
  std::uint64_t adopted_ = 0;    // id of the plan being followed
  bool want_plan_ = false;       // the sequencer asked for a plan not yet requested
};

}  // namespace hycar::controller
