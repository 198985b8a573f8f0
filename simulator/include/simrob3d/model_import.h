#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hycar/core/bounded_read.h"
#include "simrob3d/ring.h"

namespace simrob3d {

enum class UpAxis { Y, Z };

// How a 3-D environment model maps to the simulated plane.
struct ModelImportOptions {
  double metres_per_unit = 1.0;  // models come in mm, cm or m
  UpAxis up_axis = UpAxis::Z;
  double slice_height = 0.10;  // m above the model's floor (its lowest point): sensor height
  // What reading and slicing one model may allocate: the importers trust the counts a file
  // declares, so a few hundred bytes can ask for gigabytes.
  hycar::MemoryCap memory{.mib = 1024, .setting = "[world] model_max_memory_mib"};
};

// Reads any model assimp can (.3ds, .obj, .dae, .stl, .ply, ...) and cuts every mesh with the
// horizontal plane at slice_height into closed outlines; geometry that does not reach the plane
// is ignored. Throws hycar::InputError naming the file for a missing or unreadable model, or one
// with no geometry at that height, and for one whose import needs more than options.memory
// (the import runs in a child process under that cap: see read_within_memory_cap).
std::vector<Ring> slice_model(const std::filesystem::path& model,
                              const ModelImportOptions& options);

// The same in this process, with no cap on its memory: for callers that bound it themselves
// (a fuzzer's own RSS limit) and for measuring what the cap costs.
std::vector<Ring> slice_model_unbounded(const std::filesystem::path& model,
                                        const ModelImportOptions& options);

}  // namespace simrob3d
