#include "hycar/localizer/rawlog_options.h"

namespace hycar::localizer {

const config::SectionSchema<RawlogOptions>& RawlogOptions::schema() {
  using config::Range;
  using O = RawlogOptions;
  static const config::SectionSchema<RawlogOptions> s{
      "rawlog",
      "Localizing on a recorded MRPT rawlog (hycar localize): readings taken, map from a "
      ".simplemap",
      {
          {"laser_beams", &O::laser_beams, "", Range::between(1, kMaxLaserBeams),
           "beams taken from each laser scan, evenly spread over its aperture (more would "
           "underflow the particle weights)"},
          {"invalid_beams",
           config::enum_member<&O::invalid_beams>(),
           "",
           {},
           "laser beams MRPT marks invalid: skip them, or read them as max-range readings",
           {"skip", "max"}},
          {"laser_oracle",
           config::enum_member<&O::laser_oracle>(),
           "",
           {},
           "expected laser ranges: ray_cast at query time, or a precomputed table per cell and "
           "[localizer] table_headings",
           {"ray_cast", "table"}},
          {"no_match_warning_steps", &O::no_match_warning_steps, "steps", Range::at_least(1),
           "warn when no reading has matched the map after this many steps"},
          {"simplemap_max_insert_distance", &O::simplemap_max_insert_distance, "m", Range::above(0),
           ".simplemap: laser ranges beyond this do not enter the grid"},
          {"simplemap_occupancy_certainty", &O::simplemap_occupancy_certainty, "",
           Range::open(0.5, 1), ".simplemap: MRPT's maxOccupancyUpdateCertainty per insertion"},
          {"simplemap_invalid_as_free",
           &O::simplemap_invalid_as_free,
           "",
           {},
           ".simplemap: invalid laser ranges clear the cells along the beam"},
          {"max_memory_mib", &O::max_memory_mib, "MiB", Range::above(0),
           "memory reading the rawlog may take; a rawlog needing more is refused (it is read in "
           "a child process with this address-space limit; maps use [grid] max_memory_mib)"},
      }};
  return s;
}

}  // namespace hycar::localizer
