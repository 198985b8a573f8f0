#pragma once

// The tile geometry the table's parts share: its fill (expected_range_table.cpp) and its file
// format (expected_range_table_file.cpp).

#include <cstddef>

#include "hycar/localizer/expected_range_table.h"

namespace hycar::localizer::table_tiles {

inline constexpr std::size_t kTileSamples =
    static_cast<std::size_t>(ExpectedRangeTable::kTile) * ExpectedRangeTable::kTile;

// Ranges a tile holds: its samples' rows of `headings`.
inline std::size_t tile_values(int headings) {
  return kTileSamples * static_cast<std::size_t>(headings);
}

}  // namespace hycar::localizer::table_tiles
