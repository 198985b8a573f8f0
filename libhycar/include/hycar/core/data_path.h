#pragma once

#include <filesystem>
#include <string>

namespace hycar {

// Where a path written in a configuration file points: as written when absolute; otherwise
// beside the file (`base_dir`), else from the working directory, else in the shipped data
// (maps/, config/), so that a scenario can name maps/trinity.dxf from anywhere.
std::filesystem::path resolve_data_path(const std::filesystem::path& base_dir,
                                        const std::string& path);

}  // namespace hycar
