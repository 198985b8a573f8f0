#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "hycar/vital/behaviour.h"

namespace hycar::functional {

// The sequencer's states (paper §2.1.4). Each sets which behaviours the arbitrator may hear.
enum class SequencerState {
  Localizing,   // lost: wander so that the localizer gets new readings, until it is localized
  Planning,     // a plan to the current goal is asked for; stand still until it comes
  Following,    // drive along the plan, avoiding what the map does not show
  Recovering,   // no progress: wander clear for a while, then plan again
  GoalReached,  // one cycle: count it, take the next goal
  GoalFailed,   // one cycle: the goal is given up (too many re-plans, or its timeout)
  Finished,     // every goal of the mission visited: stand still
};
inline constexpr int kSequencerStates = 7;

const char* to_string(SequencerState state);

struct SequencerOptions {
  // Consecutive localized updates before the robot plans: 3 s, long enough for the localizer to
  // leave a symmetric twin of the true pose that it first settled on.
  int localized_cycles = 30;
  int lost_cycles = 20;    // consecutive not-localized updates that send it back to wander
  double recover_s = 3.0;  // time spent recovering before planning again
  // Re-plans in a row without progress before the goal is given up. A plan followed for
  // `replan_progress_m` nearer the goal clears the count, so that a long detour round obstacles
  // found one after the other is not given up as if it were stuck; goal_timeout_s still bounds
  // it. A re-plan for a path blocked ahead can come every second while the sonars are still
  // drawing an obstacle beside a narrow way, so the count is generous: at 20, goals of
  // modified.ini were given up with two thirds of their time left (100 runs: 96 reached at 20,
  // 98 at 50; the two left ran out of time).
  int max_replans = 50;
  double replan_progress_m = 0.25;
  // A goal not reached within this time is given up. 0: the goal's own time, measured on its
  // first plan: kGoalBaseCycles cycles, plus kGoalPlanFactor times the plan's length at
  // `cruise` (its cycles alone until that plan is found).
  double goal_timeout_s = 0;
  double cycle_time = 0.1;  // s
  double cruise = 0.1;      // m/s: the speed the plan is driven at
};

// The goal's own time (goal_timeout_s = 0). The base is the 300 s every goal had before it
// was measured, at the paper's 0.1 s cycles: a goal too near for its plan to count is still
// given the time to localize, re-plan and recover. Four times the first plan's drive leaves
// room for a detour round a closed way as long again as the plan and back, and for
// re-plans: an office leg of 54 m planned drove 114 m round a blocked corridor, and meeting a
// walker and a trolley on the way round took a further 400 s at 0.25 m/s.
inline constexpr double kGoalBaseCycles = 3000;
inline constexpr double kGoalPlanFactor = 4;

// What the sequencer looks at each cycle, all from the blackboard.
struct SequencerInputs {
  double time = 0;  // s
  bool localized = false;
  // The localizer started global localization over since the last step: what was tried from
  // the pose it had then says nothing about the way.
  bool relocalized = false;
  bool plan_ready = false;    // the plan asked for last has arrived
  bool plan_found = false;    // ... and joins the robot to the goal
  bool goal_reached = false;  // the plan monitor's verdicts on the plan being followed
  bool path_blocked = false;
  bool stalled = false;
  double remaining_m = -1;  // along the plan being followed to the goal (-1: none)
};

// What it decides: the state, and whether a (new) plan must be asked for this cycle.
struct SequencerOutputs {
  SequencerState state = SequencerState::Localizing;
  bool request_plan = false;
  int goal = 0;     // index of the current goal; == goal count once finished
  int replans = 0;  // of the whole mission
  int reached = 0;
};

// The functional layer's sequencer: an explicit finite-state automaton over SequencerState.
// It owns the mission's progress (which goal, how many re-plans), nothing else; the plan
// monitor judges the plan and the localizer the pose.
class Sequencer {
 public:
  Sequencer(const SequencerOptions& options, int goals, bool start_localized);

  const SequencerOutputs& step(const SequencerInputs& in);
  const SequencerOutputs& outputs() const { return out_; }

  // The behaviours a state lets the arbitrator hear.
  static std::vector<vital::BehaviourKind> active_behaviours(SequencerState state);
  // The automaton as Graphviz dot, every transition labelled with its condition.
  static void write_dot(std::ostream& out);

 private:
  void enter(SequencerState state, double time);
  void next_goal(double time, bool reached);
  // A new goal from `time`: its deadline before any plan is found.
  void start_goal(double time);
  // The goal's first plan, `length` m long, sets its deadline (goal_timeout_s = 0).
  void measure_goal(double length);
  void step_following(const SequencerInputs& in);
  // Another try at the goal: re-plan at once (the way is blocked) or after recovering (no
  // progress, or no path from here); past max_replans the goal is given up.
  void retry(double time, bool plan_at_once);

  SequencerOptions options_;
  int goals_;
  SequencerOutputs out_;
  double entered_at_ = 0;
  double goal_deadline_ = 0;    // when the current goal is given up
  bool goal_measured_ = false;  // its first plan has set goal_deadline_
  int localized_streak_ = 0;
  int lost_streak_ = 0;
  int goal_replans_ = 0;          // re-plans since the last progress along a plan
  double plan_nearest_m_ = -1;    // the nearest the plan being followed has come to the goal
  bool pending_request_ = false;  // the initial state asks for a plan on the first step
};

}  // namespace hycar::functional
