#include "hycar/maps/topo_options.h"

namespace hycar::maps {

const config::SectionSchema<TopoOptions>& TopoOptions::schema() {
  static const config::SectionSchema<TopoOptions> s{
      "topology",
      "Topological / semantic map: free space cut into regions joined by portals",
      {
          {"decomposition",
           config::enum_member<&TopoOptions::decomposition>(),
           "",
           {},
           "rooms: one region per room (cut at doors and room outlines); convex: rooms further "
           "cut into convex parts",
           {"rooms", "convex"}},
          {"min_region_area", &TopoOptions::min_region_area, "m^2", config::Range::at_least(0),
           "convex parts smaller than this join a neighbour in the same room"},
          {"convexity_tolerance", &TopoOptions::convexity_tolerance, "fraction",
           config::Range::between(0, 1),
           "a part may fall short of its convex hull by this share of its area (0 = strictly "
           "convex)"},
      }};
  return s;
}

}  // namespace hycar::maps
