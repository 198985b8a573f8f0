#pragma once

#include <mrpt/math/TPoint2D.h>

#include <string>
#include <vector>

#include "hycar/functional/functional_options.h"

namespace hycar::deliberative {
class PlanningMap;
}

namespace hycar::functional {

// The mission's goals as points: each "X Y" checked against the map, each label the free point
// of its room farthest from the walls. An InputError at [mission] goals (of `config_name`)
// names the goal and the nearest usable point or label.
std::vector<mrpt::math::TPoint2D> resolve_goals(const deliberative::PlanningMap& map,
                                                const MissionOptions& mission,
                                                const std::string& config_name);

// Refuses, with an InputError at [mission] goals naming the goal, a mission with a goal the robot
// cannot reach from `start` on the map: every way there is closed to its configuration space
// ([grid] robot_radius), a doorway narrower than the robot. Better one line before the run
// than a robot that re-plans until the goal times out.
void check_reachable(const deliberative::PlanningMap& map, const mrpt::math::TPoint2D& start,
                     const std::vector<mrpt::math::TPoint2D>& goals, const MissionOptions& mission,
                     double robot_radius, const std::string& config_name);

}  // namespace hycar::functional
