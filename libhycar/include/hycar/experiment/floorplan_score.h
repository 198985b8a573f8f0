#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hycar/experiment/floorplan_manifest.h"

namespace hycar::maps {
class TopoMap;
}

namespace hycar::experiment {

// The cell size and robot radius the floor-plan checks are stated for.
inline constexpr double kFloorplanResolution = 0.05;   // m, as hycar-dxf2topo --resolution 0.05
inline constexpr double kFloorplanRobotRadius = 0.15;  // m, for the paths (hycar plan)

// What a conversion measured, for the checks and the table.
struct FloorplanMeasures {
  double extent_x = 0, extent_y = 0;  // the grid's, m
  double free_area = 0;               // the regions' areas summed, m2
  std::size_t regions = 0;
  double connected_share = 0;  // of the free area, in the largest set of joined regions
  int paths_ok = 0, paths_total = 0;
};

// The largest set of regions joined by traversable edges, as its share of the free area (0 for
// a topology without regions), and the free area itself.
struct ConnectedShare {
  double share = 0;
  double free_area = 0;
};
ConnectedShare largest_connected_share(const maps::TopoMap& topo);

// The checks `measured` fails, each as the table shows it ("free 120 m2 (want 140-167)"); empty
// when it meets them all. The extent is within tol * extent + 0.3 m on each side.
std::vector<std::string> failed_checks(const FloorplanCheck& check,
                                       const FloorplanMeasures& measured);

struct FloorplanScore {
  bool pass = false;
  // False when there is no map to measure: the file is missing, or its conversion threw.
  bool converted = false;
  // With converted false: why (for an InputError, the first line of its message).
  std::string error;
  // Whether the conversion was refused as bad input (an InputError), which passes an
  // unreasonable plan.
  bool refused = false;
  FloorplanMeasures measured;
  std::vector<std::string> failed;  // the checks failed, as failed_checks gives them
  double seconds = 0;               // conversion, checks and paths
};

// Scores one plan of `plan_dir` as the reference scorer does: the plan converted with the
// default MapsConfig at 5 cm cells (hycar-dxf2topo PLAN -o P --resolution 0.05), measured
// against the entry's check, and each path planned as hycar plan does it (--resolution 0.05
// --robot-radius 0.15, default [planner]), on a conversion of its own at that robot radius. An
// unreasonable plan passes when its checks are met or it is refused with an InputError; any
// other failure to convert fails the plan, with its message. With `outputs`, the conversion's
// grid and topology exports are written there as PREFIX.* (OutputError when that fails).
FloorplanScore score_floorplan(const FloorplanEntry& entry, const std::filesystem::path& plan_dir,
                               const std::optional<std::filesystem::path>& outputs = {});

}  // namespace hycar::experiment
