#include "hycar/deliberative/planner_options.h"

#include "hycar/core/input_error.h"

namespace hycar::deliberative {

using config::Range;

PlannerType planner_type_from(const std::string& name) {
  if (name == "hierarchical")
    return PlannerType::Hierarchical;
  if (name == "astar")
    return PlannerType::Astar;
  if (name == "mrpt")
    return PlannerType::Mrpt;
  throw InputError({.section = "planner", .key = "type"},
                   "unknown planner '" + name + "'; expected hierarchical, astar or mrpt");
}

const char* to_string(PlannerType t) {
  switch (t) {
    case PlannerType::Hierarchical:
      return "hierarchical";
    case PlannerType::Astar:
      return "astar";
    case PlannerType::Mrpt:
      return "mrpt";
  }
  return "?";
}

const config::SectionSchema<PlannerOptions>& PlannerOptions::schema() {
  using O = PlannerOptions;
  static const config::SectionSchema<O> s{
      "planner",
      "Deliberative layer: global path planner (paper §2.1.5)",
      {
          {"type",
           config::enum_member<&O::type>(),
           "",
           {},
           "hierarchical: Dijkstra over the topological regions, then A* on the grid reduced to "
           "the regions of that route; astar: A* on the whole grid; mrpt: MRPT's "
           "PlannerSimple2D wavefront on the same grid, for reference",
           {"hierarchical", "astar", "mrpt"}},
          {"route_cost",
           config::enum_member<&O::route_cost>(),
           "",
           {},
           "how the region route is costed: portals: straight lines between the start, points "
           "along the portals and the goal; centroids: the topology's edge weights (centroid -> "
           "portal midpoint -> centroid)",
           {"portals", "centroids"}},
          {"portal_margin_radii", &O::portal_margin_radii, "robot radii", Range::at_least(0),
           "cells this close to a portal of the route may be used whatever their region, so "
           "that the path can cut the corner at a doorway"},
          {"max_reroutes", &O::max_reroutes, "", Range::at_least(0),
           "portals dropped and routes tried again when the restricted search fails, before "
           "the whole grid is searched"},
          {"portal_point_spacing_radii", &O::portal_point_spacing_radii, "robot radii",
           Range::above(0),
           "route_cost = portals: spacing of the crossing points along a portal, from one jamb "
           "(inset by the robot radius) to the other; at most 9 a portal"},
          {"route_heuristic_weight", &O::route_heuristic_weight, "", Range::at_least(1),
           "hierarchical: weight on the route's distance-to-go that guides the restricted A*; "
           "nearer 1 expands more where the best path leaves the route's crossing points, "
           "larger values trade path length for speed"},
          {"shortcut",
           &O::shortcut,
           "",
           {},
           "replace the cell staircase by the longest straight lines the configuration space "
           "allows"},
      }};
  return s;
}

}  // namespace hycar::deliberative
