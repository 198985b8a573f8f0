#include <catch2/catch.hpp>

#include "hycar/experiment/localization_score.h"

using namespace hycar;
using experiment::FaultWindow;
using experiment::LocalizationScore;

namespace {

// A state whose estimate is `error` m east of the truth at the origin.
localizer::LocalizerState state(double error, bool localized, bool relocalizing = false) {
  localizer::LocalizerState s;
  s.estimate.pose = {error, 0, 0};
  s.localized = localized;
  s.relocalizing = relocalizing;
  return s;
}

// 100 cycles: correct (1 cm) but for 0.4 m off over cycles [40, 60), not localized over
// [45, 50), restarting at 45.
LocalizationScore scored(const std::vector<FaultWindow>& faults) {
  LocalizationScore score(
      {.correct_xy = 0.05, .correct_heading = 0.17, .found_cycles = 10, .faults = faults});
  for (int c = 0; c < 100; ++c) {
    const bool off = c >= 40 && c < 60, doubt = c >= 45 && c < 50;
    score.add(c, state(off ? 0.4 : 0.01, !doubt, c == 45), {0, 0, 0});
  }
  return score;
}

}  // namespace

TEST_CASE("fault metrics: error during, detection from the onset, recovery from the end",
          "[experiment][faults]") {
  const auto m = scored({{"kick", 38, 42}}).metrics();
  CHECK(m.at("fault_kick_max_error_during_cm") == Approx(40));
  CHECK(m.at("fault_kick_detect_cycles") == 7);  // not localized at 45
  CHECK(m.at("fault_kick_recovered") == 1);
  CHECK(m.at("fault_kick_recover_cycles") == 18);  // correct again from 60 on
  CHECK(m.at("fault_kick_max_error_after_cm") == Approx(1));
}

TEST_CASE("fault metrics: a pose kept through a fault recovers at once, undetected",
          "[experiment][faults]") {
  const auto m = scored({{"calm", 70, 80}}).metrics();
  CHECK(m.at("fault_calm_max_error_during_cm") == Approx(1));
  CHECK(m.count("fault_calm_detect_cycles") == 0);
  CHECK(m.at("fault_calm_recovered") == 1);
  CHECK(m.at("fault_calm_recover_cycles") == 0);
}

TEST_CASE(
    "fault metrics: no recovery to report while a fault lasts past the run, none at all "
    "for one after it",
    "[experiment][faults]") {
  const auto m = scored({{"long", 90, 500}, {"late", 200, 210}}).metrics();
  CHECK(m.at("fault_long_max_error_during_cm") == Approx(1));
  CHECK(m.count("fault_long_recovered") == 0);
  CHECK(m.count("fault_late_max_error_during_cm") == 0);
}

TEST_CASE("fault metrics: a pose never regained is reported lost", "[experiment][faults]") {
  LocalizationScore lost({.faults = {{"off", 10, 20}}});
  for (int c = 0; c < 50; ++c)
    lost.add(c, state(c < 10 ? 0.0 : 0.3, c < 15), {0, 0, 0});
  const auto m = lost.metrics();
  CHECK(m.at("fault_off_max_error_during_cm") == Approx(30));
  CHECK(m.at("fault_off_detect_cycles") == 5);
  CHECK(m.at("fault_off_recovered") == 0);
  CHECK(m.count("fault_off_recover_cycles") == 0);
}
