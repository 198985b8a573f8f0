#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "hycar/blackboard/slot.h"
#include "hycar/core/command.h"
#include "hycar/core/sensor_frame.h"
#include "hycar/deliberative/obstacle_overlay.h"
#include "hycar/deliberative/path.h"
#include "hycar/functional/sequencer.h"
#include "hycar/localizer/localizer.h"
#include "hycar/vital/behaviour.h"

namespace hycar::controller {

// The localizer's slot: its state after the cycle's update, and the readings it was given, so
// that the map updater pairs each reading with the pose it was filtered at; and the odometry from
// the first frame to this update's, so that a module that has seen other frames can tell how far
// the robot has moved since the estimate. When the controller is drawn (a video), a subsample of
// the particles too, for the drawing: through the slot because in real time the particle filter
// is busy in the localizer's thread while the host asks.
struct LocalizerSlot {
  localizer::LocalizerState state;
  std::vector<RangeReading> readings;
  Odometry odometry;
  std::vector<mrpt::math::TPoint2D> particles;  // empty unless drawn
};

// The sequencer's slot: its state, the behaviours it lets the arbitrator hear and their
// parameter (the near target), and the mission's progress.
struct SequencerSlot {
  functional::SequencerOutputs sequencer;
  std::vector<vital::BehaviourKind> active;
  std::optional<mrpt::math::TPoint2D> target;
  int waypoint = 0;
  double remaining_m = 0;
  std::uint64_t plan_id = 0;  // the plan being followed, 0 for none
};

// A re-plan request: the functional layer asks, the deliberative layer answers with the same id.
struct PlanRequestSlot {
  std::uint64_t id = 0;
  mrpt::math::TPoint2D start;
  mrpt::math::TPoint2D goal;
  int goal_index = 0;
};

struct PlanSlot {
  std::uint64_t request_id = 0;
  deliberative::Path path;
};

// The map updater's obstacles, as an immutable snapshot the planner can keep.
struct OverlaySlot {
  std::shared_ptr<const deliberative::ObstacleOverlay> overlay;
};

struct ProposalsSlot {
  std::vector<vital::BehaviourKind> kinds;  // in priority order
  std::vector<vital::Proposal> proposals;
};

struct CommandSlot {
  Command command;
  std::optional<vital::BehaviourKind> winner;  // none: nothing engaged, or a blend
  bool blend = false;
};

// The paper's shared memory: every channel between the controller's modules, one writer each.
// The module that writes a slot claims its Writer when it is built; the others only read.
struct Board {
  explicit Board(blackboard::Visibility v)
      : localizer("localizer", v),
        sequencer("sequencer", v),
        plan_request("plan_request", v),
        plan("plan", v),
        overlay("overlay", v),
        proposals("proposals", v),
        command("command", v) {}

  blackboard::Slot<LocalizerSlot> localizer;
  blackboard::Slot<SequencerSlot> sequencer;
  blackboard::Slot<PlanRequestSlot> plan_request;
  blackboard::Slot<PlanSlot> plan;
  blackboard::Slot<OverlaySlot> overlay;
  blackboard::Slot<ProposalsSlot> proposals;
  blackboard::Slot<CommandSlot> command;

  void commit() {
    localizer.commit();
    sequencer.commit();
    plan_request.commit();
    plan.commit();
    overlay.commit();
    proposals.commit();
    command.commit();
  }
};

}  // namespace hycar::controller
