#pragma once

#include <filesystem>
#include <string>

#include "hycar/localizer/rawlog_options.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/maps_config.h"

namespace hycar::localizer {

// The known map a rawlog is localized in.
struct RawlogMap {
  std::string format;  // dxf | gridmap | simplemap
  maps::GridMap grid;
};

// Chosen by extension (.gz allowed for the MRPT formats):
// - .dxf: rasterised as `hycar maps` does, with the [dxf] and [grid] options;
// - .gridmap: an MRPT COccupancyGridMap2D, at its own geometry;
// - .simplemap: an MRPT CSimpleMap whose observations are inserted at their poses into a
//   COccupancyGridMap2D of [grid] resolution, as pf-localization builds its map.
// MRPT grids keep as free the cells more likely free than not, with the configuration space of
// [grid] robot_radius. The MRPT formats are read in a child process whose memory is capped by
// [grid] max_memory_mib (see read_within_memory_cap), and the grid must fit that cap too.
// InputError naming the file for an unknown extension, a missing or unreadable file, one without
// the expected MRPT object, or one needing more memory than the cap.
RawlogMap load_rawlog_map(const std::filesystem::path& file, const maps::MapsConfig& maps,
                          const RawlogOptions& options);

// The same with the MRPT formats read in this process, with no cap on their memory (the grid's
// own size is still checked against [grid] max_memory_mib): for callers that bound it themselves
// (a fuzzer's own RSS limit).
RawlogMap load_rawlog_map_unbounded(const std::filesystem::path& file, const maps::MapsConfig& maps,
                                    const RawlogOptions& options);

}  // namespace hycar::localizer
