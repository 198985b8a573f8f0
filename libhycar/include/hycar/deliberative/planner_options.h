#pragma once

#include <string>

#include "hycar/config/section_schema.h"

namespace hycar::deliberative {

enum class PlannerType { Hierarchical, Astar, Mrpt };
enum class RouteCost { Portals, Centroids };

// [planner]: the deliberative layer's planner and its knobs.
struct PlannerOptions {
  PlannerType type = PlannerType::Hierarchical;
  RouteCost route_cost = RouteCost::Portals;
  double portal_margin_radii = 2.0;
  int max_reroutes = 8;
  double portal_point_spacing_radii = 2.0;
  double route_heuristic_weight = 1.2;
  bool shortcut = true;

  static const config::SectionSchema<PlannerOptions>& schema();
};

const char* to_string(PlannerType t);
// The planner named `name` (as the command line gives it); throws InputError naming the choices
// otherwise.
PlannerType planner_type_from(const std::string& name);

}  // namespace hycar::deliberative
