#pragma once

#include <filesystem>
#include <functional>
#include <vector>

namespace hycar::maps {

struct Environment;

// Which exports to write for an environment. The grid: PREFIX.png, PREFIX.gridmap.gz,
// PREFIX.pgm + PREFIX.yaml, and with a robot radius PREFIX.cspace.png / .cspace.gridmap.gz.
// The topology: PREFIX.topo.json, PREFIX.dot, PREFIX.topo.png. `extra` may add files of its
// own to the same directory (it is handed the directory to write into).
struct MapOutputs {
  bool grid = true;
  bool topology = true;
  std::function<void(const std::filesystem::path& dir)> extra = {};
};

// Writes all of them or, if any fails, none. PREFIX's directory is made, with its parents, when
// missing, and what was made is removed again when the outputs fail. Returns the paths written.
std::vector<std::filesystem::path> write_map_outputs(const Environment& env,
                                                     const std::filesystem::path& prefix,
                                                     const MapOutputs& what);

// Fails early, before any work, when PREFIX's directory cannot take the outputs or cannot be
// made; makes nothing.
void check_output_prefix(const std::filesystem::path& prefix);

}  // namespace hycar::maps
