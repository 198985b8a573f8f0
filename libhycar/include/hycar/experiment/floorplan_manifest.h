#pragma once

#include <mrpt/math/TPoint2D.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hycar::experiment {

// How a careful reader judged a floor plan: convertible as drawn, convertible but hard, or not
// reasonably convertible (then a clean refusal counts as much as a map that meets the checks).
enum class FloorplanVerdict { Yes, YesWithDifficulty, Unreasonable };

// "yes", "yes-with-difficulty", "unreasonable": the manifest's spelling.
const char* to_string(FloorplanVerdict verdict);

// What a conversion at default settings and 5 cm cells must meet: the manifest entry's `check`.
struct FloorplanCheck {
  double extent_x = 0, extent_y = 0;  // m, the building's outer walls
  double extent_tol = 0.05;           // share of the extent, on top of 0.3 m of grid margin
  double free_area_min = 0, free_area_max = 0;  // m2
  int min_regions = 1;
  // Share of the free area the largest set of regions joined by traversable edges must hold;
  // none where that is not meaningful for the plan.
  std::optional<double> connected_fraction_min = {};
  // Pairs of points, in metres in the drawing's coordinates, that a 0.15 m robot must join.
  std::vector<std::pair<mrpt::math::TPoint2D, mrpt::math::TPoint2D>> paths = {};
};

struct FloorplanEntry {
  std::string file;  // the DXF, relative to the plan directory
  FloorplanVerdict verdict = FloorplanVerdict::Yes;
  FloorplanCheck check;
};

// A manifest of floor plans with their ground truth: a JSON list of objects with `file`,
// `verdict` and `check` (`extent_m` [x, y], `free_area_m2` [min, max], and optionally
// `extent_tol`, `min_regions`, `connected_fraction_min` (null allowed) and `paths`, a list of
// pairs of {"xy_m": [x, y]}), the defaults of the reference scorer for those left out. Other keys
// are the reader's notes and are not read. Anything missing, mistyped or out of range throws one
// InputError naming the file, the entry (its number and file) and the key.
std::vector<FloorplanEntry> load_floorplan_manifest(const std::filesystem::path& path);

}  // namespace hycar::experiment
