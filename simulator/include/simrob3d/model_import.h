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

// A model's surface in metres, in the world frame (z up), as triangles; `floor` is its lowest
// point, the height everything else is measured from.
struct ModelPoint {
  double x, y, z;
};
struct ModelTriangle {
  ModelPoint p[3];
};
struct ModelMesh {
  std::vector<ModelTriangle> triangles;
  double floor = 0;
};

// Reads the model as slice_model does (in a child under options.memory), without cutting it.
ModelMesh import_model(const std::filesystem::path& model, const ModelImportOptions& options);

// The closed outlines where the plane `height` above the mesh's floor cuts it, as slice_model
// finds them; none when nothing crosses the plane or no outline closes (`open_chains` counts
// those that did not).
std::vector<Ring> slice_mesh(const ModelMesh& mesh, double height, int* open_chains = nullptr);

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
