#include "hycar/functional/mission.h"

#include "hycar/deliberative/place.h"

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

}  // namespace hycar::functional
