#include "hycar/functional/mission.h"

#include <cstdio>

#include "hycar/core/input_error.h"
#include "hycar/deliberative/place.h"
#include "hycar/deliberative/reachable.h"

namespace hycar::functional {

std::vector<mrpt::math::TPoint2D> resolve_goals(const deliberative::PlanningMap& map,
                                                const MissionOptions& mission,
                                                const std::string& config_name) {
  std::vector<mrpt::math::TPoint2D> goals;
  for (std::size_t i = 0; i < mission.goals.size(); ++i) {
    const std::string what = "goal " + std::to_string(i + 1);
    const InputLocation where{
        .file = config_name, .section = "mission", .key = "goals", .entity = what};
    goals.push_back(deliberative::resolve_place(map, nullptr, mission.goals[i], where, what));
  }
  return goals;
}

void check_reachable(const deliberative::PlanningMap& map, const mrpt::math::TPoint2D& start,
                     const std::vector<mrpt::math::TPoint2D>& goals, const MissionOptions& mission,
                     double robot_radius, const std::string& config_name) {
  const std::vector<std::uint8_t> reached = deliberative::reachable_cells(map, start);
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const std::int64_t cell = map.cell_at(goals[i]);
    if (cell >= 0 && reached[static_cast<std::size_t>(cell)])
      continue;
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "'%s' at (%.2f, %.2f) cannot be reached from the start (%.2f, %.2f): every way "
                  "there passes an opening narrower than the robot, %.2f m across ([grid] "
                  "robot_radius %.3g m)",
                  mission.goals[i].c_str(), goals[i].x, goals[i].y, start.x, start.y,
                  2 * robot_radius, robot_radius);
    throw InputError({.file = config_name,
                      .section = "mission",
                      .key = "goals",
                      .entity = "goal " + std::to_string(i + 1)},
                     buf);
  }
}

}  // namespace hycar::functional
