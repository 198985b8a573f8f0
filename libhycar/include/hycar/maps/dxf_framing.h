#pragma once

#include <filesystem>

namespace hycar::maps {

// Checks the framing every ASCII DXF has, so that an empty, foreign, binary or cut-off file is
// named for what it is instead of yielding an empty drawing.
// Throws InputError naming the file and what is wrong.
void check_dxf_framing(const std::filesystem::path& path);

}  // namespace hycar::maps
