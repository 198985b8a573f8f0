#pragma once

#include <mrpt/math/TPose2D.h>

#include <vector>

#include "hycar/core/robot_model.h"

namespace hycar::functional {

// One sonar reading of the cycle with what the localizer made of it.
struct SonarObservation {
  SensorMount mount;  // where it looks from, in the robot frame
  double range = 0;   // m; the mount's max_range when nothing answered
  // The localizer's distance filter left it out (LocalizerState::filtered): the map does not
  // explain it, so it is the only kind of echo that can reveal an unmapped obstacle.
  bool unmapped = false;
};

// What the map updater reads in one cycle. The pose is the localizer's estimate, never ground
// truth: the overlay must sit where the planners, which plan from that estimate, expect it.
struct MapUpdateInput {
  double time = 0;  // s, the sensor frame's; non-decreasing from one update to the next
  mrpt::math::TPose2D pose;
  std::vector<SonarObservation> readings;
};

}  // namespace hycar::functional
