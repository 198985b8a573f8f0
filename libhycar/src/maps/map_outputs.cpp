#include "hycar/maps/map_outputs.h"

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"
#include "hycar/core/output_error.h"
#include "hycar/core/staged_outputs.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/grid_export.h"
#include "hycar/maps/topo_export.h"

namespace hycar::maps {
namespace fs = std::filesystem;
namespace {

fs::path with_suffix(const fs::path& prefix, const std::string& suffix) {
  return fs::path(prefix.string() + suffix);
}

fs::path directory_of(const fs::path& prefix) {
  return prefix.parent_path().empty() ? fs::path(".") : prefix.parent_path();
}

// The directories on the way to `dir` that do not exist yet, innermost first.
std::vector<fs::path> missing_directories(const fs::path& dir) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path d = dir; !d.empty() && !fs::exists(d, ec); d = d.parent_path()) {
    missing.push_back(d);
    if (d == d.parent_path())
      break;
  }
  return missing;
}

std::vector<fs::path> write_staged(const Environment& env, const fs::path& dir,
                                   const std::string& stem, const MapOutputs& what) {
  return write_all_or_nothing(dir, [&](const fs::path& staging) {
    const fs::path p = staging / stem;
    if (what.grid) {
      save_grid_png(env.grid, with_suffix(p, ".png"));
      save_gridmap_gz(env.grid, with_suffix(p, ".gridmap.gz"));
      save_ros_map(env.grid, p);
      if (env.grid.robot_radius() > 0) {
        save_grid_png(env.grid, with_suffix(p, ".cspace.png"), true);
        save_gridmap_gz(env.grid, with_suffix(p, ".cspace.gridmap.gz"), true);
      }
    }
    if (what.topology && env.topology) {
      save_topo_json(*env.topology, env.grid, env.drawing.file, with_suffix(p, ".topo.json"));
      save_topo_dot(*env.topology, with_suffix(p, ".dot"));
      save_topo_png(*env.topology, env.grid, with_suffix(p, ".topo.png"));
    }
    if (what.extra)
      what.extra(staging);
  });
}

}  // namespace

void check_output_prefix(const fs::path& prefix) {
  if (prefix.empty() || prefix.filename().empty()) {
    throw InputError({.file = prefix.string()}, "output prefix must name a file, not a directory");
  }
  // A missing directory is made when the outputs are written, after the conversion, so that a
  // failed conversion leaves none behind; here only whether it can be made.
  try {
    check_directory_creatable(directory_of(prefix));
  } catch (const OutputError& e) {
    throw OutputError({.file = prefix.string()}, e.problem());
  }
}

std::vector<fs::path> write_map_outputs(const Environment& env, const fs::path& prefix,
                                        const MapOutputs& what) {
  const fs::path dir = directory_of(prefix);
  const std::vector<fs::path> made = missing_directories(dir);
  // Outputs that fail leave nothing behind, not even the directories made for them.
  auto unmake = [&] {
    std::error_code ec;
    for (const auto& d : made)
      fs::remove(d, ec);  // removes only an empty directory: nothing of anyone else's goes
  };
  try {
    ensure_writable_directory(dir);
  } catch (const OutputError& e) {
    unmake();
    throw OutputError({.file = prefix.string()}, e.problem());
  }
  try {
    return write_staged(env, dir, prefix.filename().string(), what);
  } catch (...) {
    unmake();
    throw;
  }
}

}  // namespace hycar::maps
