#pragma once

#include <string>

#include "hycar/config/section_schema.h"

namespace hycar::maps {

enum class Decomposition { Rooms, Convex };

// [topology]: how free space is cut into regions.
struct TopoOptions {
  Decomposition decomposition = Decomposition::Convex;
  double min_region_area = 0.05;
  double convexity_tolerance = 0.05;

  static const config::SectionSchema<TopoOptions>& schema();
};

}  // namespace hycar::maps
