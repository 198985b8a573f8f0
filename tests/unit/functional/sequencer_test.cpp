#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include "hycar/functional/sequencer.h"

using hycar::functional::Sequencer;
using hycar::functional::SequencerInputs;
using hycar::functional::SequencerOptions;
using hycar::functional::SequencerState;
using hycar::vital::BehaviourKind;

namespace {

SequencerOptions options() {
  SequencerOptions o;
  o.localized_cycles = 3;
  o.lost_cycles = 4;
  o.recover_s = 1.0;
  o.max_replans = 2;
  o.goal_timeout_s = 100;
  return o;
}

SequencerInputs at(double time, bool localized = true) {
  SequencerInputs in;
  in.time = time;
  in.localized = localized;
  return in;
}

// Steps a sequencer that starts localized through its first plan into Following.
void into_following(Sequencer& s, double time = 0) {
  REQUIRE(s.step(at(time)).request_plan);
  auto in = at(time + 0.1);
  in.plan_ready = in.plan_found = true;
  REQUIRE(s.step(in).state == SequencerState::Following);
}

bool has(const std::vector<BehaviourKind>& v, BehaviourKind k) {
  return std::find(v.begin(), v.end(), k) != v.end();
}

}  // namespace

TEST_CASE("sequencer: lost at the start, it wanders until localized, then plans", "[functional]") {
  Sequencer s(options(), 2, false);
  CHECK(s.outputs().state == SequencerState::Localizing);
  CHECK(has(Sequencer::active_behaviours(SequencerState::Localizing), BehaviourKind::Wander));
  CHECK_FALSE(
      has(Sequencer::active_behaviours(SequencerState::Localizing), BehaviourKind::MoveToTarget));
  CHECK(s.step(at(0.1, true)).state == SequencerState::Localizing);
  CHECK(s.step(at(0.2, false)).state == SequencerState::Localizing);  // the streak restarts
  s.step(at(0.3));
  s.step(at(0.4));
  const auto& out = s.step(at(0.5));
  CHECK(out.state == SequencerState::Planning);
  CHECK(out.request_plan);
}

TEST_CASE("sequencer: told its pose, it asks for a plan on its first step", "[functional]") {
  Sequencer s(options(), 1, true);
  CHECK(s.outputs().state == SequencerState::Planning);
  CHECK(s.step(at(0)).request_plan);
  CHECK_FALSE(s.step(at(0.1)).request_plan);  // once
  CHECK(Sequencer::active_behaviours(SequencerState::Planning) ==
        std::vector<BehaviourKind>{BehaviourKind::Stop});
}

TEST_CASE("sequencer: a plan found starts following, none, tried again, gives the goal up",
          "[functional]") {
  Sequencer s(options(), 2, true);
  into_following(s);
  CHECK(has(Sequencer::active_behaviours(SequencerState::Following), BehaviourKind::MoveToTarget));

  // No path from here: recover (wander off) and try again, up to max_replans (2) times.
  Sequencer t(options(), 2, true);
  t.step(at(0));
  auto none = at(0.1);
  none.plan_ready = true;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    CHECK(t.step(none).state == SequencerState::Recovering);
    CHECK(t.outputs().replans == attempt);
    none.time += 1.0;
    REQUIRE(t.step(at(none.time)).request_plan);
    none.time += 0.1;
  }
  CHECK(t.step(none).state == SequencerState::GoalFailed);
  const auto& next = t.step(at(none.time + 0.1));
  CHECK(next.state == SequencerState::Planning);
  CHECK(next.goal == 1);
  CHECK(next.request_plan);
  CHECK(next.reached == 0);
}

TEST_CASE("sequencer: goals reached in turn, then finished", "[functional]") {
  Sequencer s(options(), 2, true);
  into_following(s);
  auto reached = at(1);
  reached.goal_reached = true;
  CHECK(s.step(reached).state == SequencerState::GoalReached);
  CHECK(s.outputs().reached == 1);
  const auto& second = s.step(at(1.1));
  CHECK(second.state == SequencerState::Planning);
  CHECK(second.goal == 1);
  auto found = at(1.2);
  found.plan_ready = found.plan_found = true;
  s.step(found);
  reached.time = 2;
  s.step(reached);
  CHECK(s.step(at(2.1)).state == SequencerState::Finished);
  CHECK(s.outputs().goal == 2);
  CHECK(s.outputs().reached == 2);
  CHECK(s.step(at(3)).state == SequencerState::Finished);
}

TEST_CASE("sequencer: a blocked path re-plans, a stall recovers first", "[functional]") {
  Sequencer s(options(), 1, true);
  into_following(s);
  auto blocked = at(1);
  blocked.path_blocked = true;
  const auto& replan = s.step(blocked);
  CHECK(replan.state == SequencerState::Planning);
  CHECK(replan.request_plan);
  CHECK(replan.replans == 1);

  auto found = at(1.1);
  found.plan_ready = found.plan_found = true;
  s.step(found);
  auto stalled = at(2);
  stalled.stalled = true;
  CHECK(s.step(stalled).state == SequencerState::Recovering);
  CHECK(s.outputs().replans == 2);
  CHECK(has(Sequencer::active_behaviours(SequencerState::Recovering), BehaviourKind::Wander));
  CHECK(s.step(at(2.5)).state == SequencerState::Recovering);
  const auto& after = s.step(at(3.0));
  CHECK(after.state == SequencerState::Planning);
  CHECK(after.request_plan);
}

TEST_CASE("sequencer: more re-plans than allowed give the goal up", "[functional]") {
  Sequencer s(options(), 1, true);
  into_following(s);
  for (int i = 0; i < 2; ++i) {
    auto blocked = at(1 + i);
    blocked.path_blocked = true;
    REQUIRE(s.step(blocked).state == SequencerState::Planning);
    auto found = at(1.5 + i);
    found.plan_ready = found.plan_found = true;
    REQUIRE(s.step(found).state == SequencerState::Following);
  }
  auto blocked = at(5);
  blocked.path_blocked = true;
  CHECK(s.step(blocked).state == SequencerState::GoalFailed);
  CHECK(s.step(at(5.1)).state == SequencerState::Finished);
  CHECK(s.outputs().reached == 0);
}

TEST_CASE("sequencer: re-plans from before a relocalization do not count", "[functional]") {
  const auto blocked_twice = [](Sequencer& s, double time) {
    for (int i = 0; i < 2; ++i) {
      auto blocked = at(time + i);
      blocked.path_blocked = true;
      REQUIRE(s.step(blocked).state == SequencerState::Planning);
      auto found = at(time + i + 0.5);
      found.plan_ready = found.plan_found = true;
      REQUIRE(s.step(found).state == SequencerState::Following);
    }
  };
  const auto third_block = [](Sequencer& s, double time, bool relocalized) {
    auto again = at(time);
    again.relocalized = relocalized;
    REQUIRE(s.step(again).state == SequencerState::Following);
    auto blocked = at(time + 0.5);
    blocked.path_blocked = true;
    return s.step(blocked).state;
  };
  // Two re-plans (max_replans) made from a wrong pose, then the localizer starts over: the
  // third is the first from the new fix.
  Sequencer relocalized(options(), 1, true);
  into_following(relocalized);
  blocked_twice(relocalized, 1);
  CHECK(third_block(relocalized, 4, true) == SequencerState::Planning);
  // The same without the relocalization is one re-plan too many.
  Sequencer same_fix(options(), 1, true);
  into_following(same_fix);
  blocked_twice(same_fix, 1);
  CHECK(third_block(same_fix, 4, false) == SequencerState::GoalFailed);
}

TEST_CASE("sequencer: progress along a plan clears the re-plan count", "[functional]") {
  Sequencer s(options(), 1, true);
  into_following(s);
  // Five blocks on the way, each after the plan took the robot 0.3 m nearer the goal: a long
  // detour, not a robot stuck, so more than max_replans (2) of them are allowed.
  double remaining = 5.0, time = 1;
  for (int i = 0; i < 5; ++i) {
    auto going = at(time);
    going.remaining_m = remaining;
    REQUIRE(s.step(going).state == SequencerState::Following);
    going.time = time += 0.5;
    going.remaining_m = remaining -= 0.3;
    REQUIRE(s.step(going).state == SequencerState::Following);
    auto blocked = at(time += 0.5);
    blocked.path_blocked = true;
    REQUIRE(s.step(blocked).state == SequencerState::Planning);
    auto found = at(time += 0.5);
    found.plan_ready = found.plan_found = true;
    REQUIRE(s.step(found).state == SequencerState::Following);
  }
  CHECK(s.outputs().replans == 5);
  // Progress of less than replan_progress_m (0.25) does not count: with the last block above,
  // two more make three in a row, one more than allowed.
  for (int i = 0; i < 2; ++i) {
    auto creeping = at(time += 0.5);
    creeping.remaining_m = remaining -= 0.1;
    REQUIRE(s.step(creeping).state == SequencerState::Following);
    auto blocked = at(time += 0.5);
    blocked.path_blocked = true;
    const SequencerState next = s.step(blocked).state;
    if (i < 1) {
      REQUIRE(next == SequencerState::Planning);
      auto found = at(time += 0.5);
      found.plan_ready = found.plan_found = true;
      REQUIRE(s.step(found).state == SequencerState::Following);
    } else {
      CHECK(next == SequencerState::GoalFailed);
    }
  }
}

TEST_CASE("sequencer: lost while following, it localizes again and re-plans", "[functional]") {
  Sequencer s(options(), 1, true);
  into_following(s);
  for (int i = 0; i < 3; ++i)
    REQUIRE(s.step(at(1 + 0.1 * i, false)).state == SequencerState::Following);
  CHECK(s.step(at(1.3, false)).state == SequencerState::Localizing);
  for (int i = 0; i < 2; ++i)
    s.step(at(2 + 0.1 * i));
  CHECK(s.step(at(2.2)).state == SequencerState::Planning);
}

TEST_CASE("sequencer: a goal past its timeout is given up", "[functional]") {
  auto o = options();
  o.goal_timeout_s = 10;
  Sequencer s(o, 2, true);
  into_following(s);
  CHECK(s.step(at(9)).state == SequencerState::Following);
  CHECK(s.step(at(10.5)).state == SequencerState::GoalFailed);
  CHECK(s.step(at(10.6)).goal == 1);
}

TEST_CASE("sequencer: a goal's own time is measured on its first plan", "[functional]") {
  auto o = options();
  o.goal_timeout_s = 0;
  o.cycle_time = 0.01;  // a base of 30 s
  o.cruise = 0.5;
  Sequencer s(o, 2, true);
  REQUIRE(s.step(at(0)).request_plan);
  // A 20 m plan: four times its 40 s drive on top of the base, 190 s in all.
  auto first = at(0.1);
  first.plan_ready = first.plan_found = true;
  first.remaining_m = 20;
  REQUIRE(s.step(first).state == SequencerState::Following);
  // A later, shorter plan of the same goal does not shorten its time.
  auto shorter = at(50);
  shorter.path_blocked = true;
  REQUIRE(s.step(shorter).state == SequencerState::Planning);
  auto replan = at(50.1);
  replan.plan_ready = replan.plan_found = true;
  replan.remaining_m = 2;
  REQUIRE(s.step(replan).state == SequencerState::Following);
  CHECK(s.step(at(189)).state == SequencerState::Following);
  CHECK(s.step(at(190.5)).state == SequencerState::GoalFailed);
  // The next goal starts again from the base: given up 30 s on while no plan is found.
  CHECK(s.step(at(191)).state == SequencerState::Planning);
  CHECK(s.step(at(220)).state == SequencerState::Planning);
  CHECK(s.step(at(221.5)).state == SequencerState::GoalFailed);
}

TEST_CASE("sequencer: the dot drawing has every state and names behaviours", "[functional]") {
  std::ostringstream dot;
  Sequencer::write_dot(dot);
  const std::string text = dot.str();
  for (const char* state : {"localizing", "planning", "following", "recovering", "goal_reached",
                            "goal_failed", "finished"})
    CHECK(text.find(std::string(state) + " [label") != std::string::npos);
  CHECK(text.find("move_to_target") != std::string::npos);
  CHECK(text.find("following -> recovering") != std::string::npos);
}
