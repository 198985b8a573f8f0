#include "hycar/functional/sequencer.h"

#include <utility>

#include "hycar/vital/vital_options.h"

namespace hycar::functional {

using vital::BehaviourKind;

const char* to_string(SequencerState state) {
  switch (state) {
    case SequencerState::Localizing:
      return "localizing";
    case SequencerState::Planning:
      return "planning";
    case SequencerState::Following:
      return "following";
    case SequencerState::Recovering:
      return "recovering";
    case SequencerState::GoalReached:
      return "goal_reached";
    case SequencerState::GoalFailed:
      return "goal_failed";
    case SequencerState::Finished:
      return "finished";
  }
  return "?";
}

Sequencer::Sequencer(const SequencerOptions& options, int goals, bool start_localized)
    : options_(options), goals_(goals) {
  start_goal(0);
  // Told where it starts, the robot plans at once; lost, it first wanders until localized.
  enter(goals == 0 ? SequencerState::Finished
                   : (start_localized ? SequencerState::Planning : SequencerState::Localizing),
        0);
  pending_request_ = out_.state == SequencerState::Planning;
}

void Sequencer::enter(SequencerState state, double time) {
  // Progress is measured along each plan from where it was first followed.
  if (state == SequencerState::Following && out_.state != SequencerState::Following)
    plan_nearest_m_ = -1;
  out_.state = state;
  entered_at_ = time;
}

void Sequencer::start_goal(double time) {
  goal_measured_ = options_.goal_timeout_s > 0;
  goal_deadline_ =
      time + (goal_measured_ ? options_.goal_timeout_s : kGoalBaseCycles * options_.cycle_time);
}

void Sequencer::measure_goal(double length) {
  if (goal_measured_ || length < 0)
    return;
  goal_measured_ = true;
  goal_deadline_ += kGoalPlanFactor * length / options_.cruise;
}

void Sequencer::next_goal(double time, bool reached) {
  enter(reached ? SequencerState::GoalReached : SequencerState::GoalFailed, time);
  if (reached)
    ++out_.reached;
}

const SequencerOutputs& Sequencer::step(const SequencerInputs& in) {
  out_.request_plan = std::exchange(pending_request_, false);
  localized_streak_ = in.localized ? localized_streak_ + 1 : 0;
  lost_streak_ = in.localized ? 0 : lost_streak_ + 1;
  const bool lost = lost_streak_ >= options_.lost_cycles;
  // Re-plans from a wrong pose were tried against walls that are elsewhere: the count starts
  // again (lost.ini: goals given up after the fix was found, for re-plans made before it).
  if (in.relocalized)
    goal_replans_ = 0;
  const bool goal_active = out_.state != SequencerState::Finished &&
                           out_.state != SequencerState::GoalReached &&
                           out_.state != SequencerState::GoalFailed;
  if (goal_active && out_.state != SequencerState::Localizing && in.time > goal_deadline_) {
    next_goal(in.time, false);
    return out_;
  }
  switch (out_.state) {
    case SequencerState::Localizing:
      if (localized_streak_ >= options_.localized_cycles) {
        enter(SequencerState::Planning, in.time);
        out_.request_plan = true;
      }
      break;
    case SequencerState::Planning:
      if (lost)
        enter(SequencerState::Localizing, in.time);
      else if (in.plan_ready && in.plan_found) {
        measure_goal(in.remaining_m);
        enter(SequencerState::Following, in.time);
      } else if (in.plan_ready)
        retry(in.time, false);  // no path from here: perhaps from a little way off
      break;
    case SequencerState::Following:
      step_following(in);
      if (lost && out_.state == SequencerState::Following)
        enter(SequencerState::Localizing, in.time);
      break;
    case SequencerState::Recovering:
      if (lost)
        enter(SequencerState::Localizing, in.time);
      else if (in.time - entered_at_ >= options_.recover_s) {
        enter(SequencerState::Planning, in.time);
        out_.request_plan = true;
      }
      break;
    case SequencerState::GoalReached:
    case SequencerState::GoalFailed:
      ++out_.goal;
      goal_replans_ = 0;
      start_goal(in.time);
      if (out_.goal >= goals_) {
        enter(SequencerState::Finished, in.time);
      } else {
        enter(lost ? SequencerState::Localizing : SequencerState::Planning, in.time);
        out_.request_plan = out_.state == SequencerState::Planning;
      }
      break;
    case SequencerState::Finished:
      break;
  }
  return out_;
}

void Sequencer::step_following(const SequencerInputs& in) {
  if (in.goal_reached) {
    next_goal(in.time, true);
    return;
  }
  if (in.remaining_m >= 0) {
    if (plan_nearest_m_ < 0) {
      plan_nearest_m_ = in.remaining_m;
    } else if (in.remaining_m <= plan_nearest_m_ - options_.replan_progress_m) {
      plan_nearest_m_ = in.remaining_m;
      goal_replans_ = 0;
    }
  }
  if (in.path_blocked || in.stalled)
    retry(in.time, in.path_blocked && !in.stalled);
}

void Sequencer::retry(double time, bool plan_at_once) {
  if (++goal_replans_ > options_.max_replans) {
    next_goal(time, false);
    return;
  }
  ++out_.replans;
  if (plan_at_once) {
    enter(SequencerState::Planning, time);
    out_.request_plan = true;
  } else {
    enter(SequencerState::Recovering, time);
  }
}

std::vector<BehaviourKind> Sequencer::active_behaviours(SequencerState state) {
  switch (state) {
    case SequencerState::Localizing:
    case SequencerState::Recovering:
      return {BehaviourKind::Stop, BehaviourKind::GoBack, BehaviourKind::AvoidObstacles,
              BehaviourKind::Wander};
    case SequencerState::Following:
      return {BehaviourKind::Stop, BehaviourKind::GoBack, BehaviourKind::AvoidObstacles,
              BehaviourKind::MoveToTarget};
    case SequencerState::Planning:
    case SequencerState::GoalReached:
    case SequencerState::GoalFailed:
    case SequencerState::Finished:
      return {BehaviourKind::Stop};
  }
  return {BehaviourKind::Stop};
}

void Sequencer::write_dot(std::ostream& out) {
  using S = SequencerState;
  struct Edge {
    S from, to;
    const char* when;
  };
  static const Edge edges[] = {
      {S::Localizing, S::Planning, "localized for localized_cycles"},
      {S::Planning, S::Following, "plan found"},
      {S::Planning, S::Recovering, "no path (re-plan after recover_s)"},
      {S::Planning, S::GoalFailed, "no path, more than max_replans"},
      {S::Planning, S::Localizing, "lost for lost_cycles"},
      {S::Following, S::GoalReached, "within goal_tolerance"},
      {S::Following, S::Planning, "path blocked by the overlay (re-plan)"},
      {S::Following, S::Recovering, "no progress for stall_s"},
      {S::Following, S::GoalFailed, "more than max_replans"},
      {S::Following, S::Localizing, "lost for lost_cycles"},
      {S::Recovering, S::Planning, "after recover_s (re-plan)"},
      {S::Recovering, S::Localizing, "lost for lost_cycles"},
      {S::Planning, S::GoalFailed, "goal_timeout_s"},
      {S::Following, S::GoalFailed, "goal_timeout_s"},
      {S::Recovering, S::GoalFailed, "goal_timeout_s"},
      {S::GoalReached, S::Planning, "goals left"},
      {S::GoalFailed, S::Planning, "goals left"},
      {S::GoalReached, S::Finished, "no goal left"},
      {S::GoalFailed, S::Finished, "no goal left"},
      {S::GoalReached, S::Localizing, "goals left, lost"},
      {S::GoalFailed, S::Localizing, "goals left, lost"},
  };
  out << "digraph sequencer {\n  rankdir=LR;\n  node [shape=box, style=rounded];\n";
  for (int i = 0; i < kSequencerStates; ++i) {
    const S s = static_cast<S>(i);
    out << "  " << to_string(s) << " [label=\"" << to_string(s) << "\\n";
    const auto active = active_behaviours(s);
    for (std::size_t k = 0; k < active.size(); ++k)
      out << (k ? ", " : "") << vital::to_string(active[k]);
    out << "\"];\n";
  }
  for (const Edge& e : edges)
    out << "  " << to_string(e.from) << " -> " << to_string(e.to) << " [label=\"" << e.when
        << "\"];\n";
  out << "}\n";
}

}  // namespace hycar::functional
