#pragma once

#include <string>

#include "hycar/config/section_schema.h"

namespace hycar::localizer {

enum class InvalidBeams { Skip, Max };
enum class LaserOracle { RayCast, Table };

// [rawlog]: how `hycar localize` turns an MRPT rawlog into the localizer's readings, and how it
// builds a grid from a .simplemap (the resolution and robot radius come from [grid]).
struct RawlogOptions {
  // More beams than a scanner has make no sense; past this the update only slows down.
  static constexpr int kMaxLaserBeams = 1081;

  int laser_beams = 45;
  InvalidBeams invalid_beams = InvalidBeams::Skip;
  LaserOracle laser_oracle = LaserOracle::RayCast;
  int no_match_warning_steps = 50;

  // Building the grid from a .simplemap, as MRPT's pf-localization does (its [MetricMap]
  // insertion options of localization_demo.ini are the defaults).
  double simplemap_max_insert_distance = 15.0;
  double simplemap_occupancy_certainty = 0.55;
  bool simplemap_invalid_as_free = true;

  // What reading the rawlog may allocate (see read_within_memory_cap): MRPT trusts the lengths
  // a file declares, so a corrupt one can ask for gigabytes.
  double max_memory_mib = 1024;

  static const config::SectionSchema<RawlogOptions>& schema();
};

}  // namespace hycar::localizer
