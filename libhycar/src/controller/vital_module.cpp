#include "hycar/controller/vital_module.h"

#include <algorithm>
#include <cmath>

#include "hycar/core/odometry.h"

namespace hycar::controller {

namespace {

// The pose after an odometry increment given in the pose's own frame.
mrpt::math::TPose2D advance(const mrpt::math::TPose2D& p, const Odometry& o) {
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  return {p.x + c * o.dx - s * o.dy, p.y + s * o.dx + c * o.dy, p.phi + o.dtheta};
}

}  // namespace

VitalModule::VitalModule(const vital::VitalOptions& options, const RobotModel& robot,
                         std::uint64_t seed, Board& board)
    : robot_(robot),
      kinds_(options.priority),
      arbitrator_(vital::Arbitrator::create(options.fusion)),
      board_(board),
      proposals_out_(board.proposals.claim_writer()),
      command_out_(board.command.claim_writer()) {
  for (const vital::BehaviourKind k : kinds_)
    behaviours_.push_back(vital::make_behaviour(k, options, robot, seed));
}

bool VitalModule::active(vital::BehaviourKind kind, const SequencerSlot* sequencer) const {
  // Before the sequencer has said anything the robot only guards itself.
  if (sequencer == nullptr)
    return kind == vital::BehaviourKind::Stop;
  return std::find(sequencer->active.begin(), sequencer->active.end(), kind) !=
         sequencer->active.end();
}

void VitalModule::step(const SensorFrame& frame) {
  const auto localizer = board_.localizer.read();
  const auto sequencer = board_.sequencer.read();
  vital::VitalContext context{robot_, command_, std::nullopt, std::nullopt, wanted_};
  odometry_ = compose(odometry_, frame.odometry);
  if (localizer) {
    // The odometry since the estimate's frame: this frame's own when the estimate was made at the
    // frame of the last step (always so in lock-step), else the dead-reckoned difference.
    const Odometry since = localizer.cycle == previous_cycle_
                               ? frame.odometry
                               : between(localizer->odometry, odometry_);
    context.pose = advance(localizer->state.estimate.pose, since);
  }
  previous_cycle_ = frame.cycle;
  if (sequencer)
    context.target = sequencer->target;

  ProposalsSlot proposals;
  for (std::size_t i = 0; i < behaviours_.size(); ++i) {
    if (!active(kinds_[i], sequencer ? sequencer.value.get() : nullptr))
      continue;
    proposals.kinds.push_back(kinds_[i]);
    proposals.proposals.push_back(behaviours_[i]->propose(frame, context));
  }
  const vital::Arbitration decision = arbitrator_->decide(proposals.proposals);
  command_ = decision.command;
  wanted_ = decision.wanted;
  CommandSlot out;
  out.command = command_;
  out.blend = decision.winner == vital::Arbitration::kBlend;
  if (decision.winner >= 0)
    out.winner = proposals.kinds[static_cast<std::size_t>(decision.winner)];
  proposals_out_.publish(std::move(proposals), frame.cycle);
  command_out_.publish(out, frame.cycle);
}

}  // namespace hycar::controller
