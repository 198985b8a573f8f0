#include "simrob3d/model_import.h"

#include <assimp/commonMetaData.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>

#include "hycar/core/input_error.h"

namespace simrob3d {
namespace {

namespace fs = std::filesystem;

using P3 = ModelPoint;
using Triangle = ModelTriangle;

[[noreturn]] void fail(const fs::path& model, const std::string& problem) {
  throw hycar::InputError({.file = model.string()}, problem);
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.pop_back();
  return s.empty() ? "unknown error" : s;
}

std::string metres(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  if (std::fabs(std::strtod(buf, nullptr) - v) > 1e-9)
    std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// How the coordinates assimp hands over relate to the file's own. Two of its importers change
// them: the 3DS one turns the format's Z up into assimp's Y up, and the Collada one applies the
// file's <unit> and <up_axis>, leaving metres, Y up.
struct SourceFrame {
  aiMatrix4x4 undo;        // applied on top of the root's transformation
  double metres_per_unit;  // then these, as for any other format
  bool y_up;
};

SourceFrame source_frame(const aiScene& scene, const ModelImportOptions& options) {
  std::string format;
  if (scene.mMetaData) {
    aiString value;
    if (scene.mMetaData->Get(AI_METADATA_SOURCE_FORMAT, value))
      format = value.C_Str();
  }
  SourceFrame frame{aiMatrix4x4(), options.metres_per_unit, options.up_axis == UpAxis::Y};
  if (format.find("3DS") != std::string::npos) {
    // The inverse of the importer's (x, y, z) -> (x, z, -y), so that a .3ds model's up axis is
    // the one its author used (Z in 3ds Max), like every format without an orientation of its own.
    frame.undo = aiMatrix4x4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
  } else if (format.find("Collada") != std::string::npos) {
    // A Collada file says what its unit and up axis are; what it says wins over the options.
    frame.metres_per_unit = 1.0;
    frame.y_up = true;
  }
  return frame;
}

// Every triangle of the model in metres, Z up, placed by its node transforms.
std::vector<Triangle> load_triangles(const fs::path& model, const ModelImportOptions& options) {
  std::error_code ec;
  if (!fs::exists(model, ec))
    fail(model, "no such model file");
  if (!fs::is_regular_file(model, ec))
    fail(model, "not a regular file");

  Assimp::Importer importer;
  // Lines and points cannot bound anything in the plane; dropping them leaves pure triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Node transforms are applied below rather than by aiProcess_PreTransformVertices, because
  // the root's transformation must first lose what the importer added (source_frame).
  const aiScene* scene = importer.ReadFile(
      model.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                          aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode)
    fail(model, "cannot read model: " + one_line(importer.GetErrorString()));

  const SourceFrame frame = source_frame(*scene, options);
  const double k = frame.metres_per_unit;
  std::vector<Triangle> triangles;
  auto add_node = [&](auto&& self, const aiNode& node, const aiMatrix4x4& parent) -> void {
    const aiMatrix4x4 m = parent * node.mTransformation;
    // In double: float sums would round a model far from its origin by more than the 1e-6 m
    // within which slice_mesh welds cut points.
    auto place = [&](const aiVector3D& v) {
      const double vx = v.x, vy = v.y, vz = v.z;
      const double x = k * (m.a1 * vx + m.a2 * vy + m.a3 * vz + m.a4);
      const double y = k * (m.b1 * vx + m.b2 * vy + m.b3 * vz + m.b4);
      const double z = k * (m.c1 * vx + m.c2 * vy + m.c3 * vz + m.c4);
      return frame.y_up ? P3{x, -z, y} : P3{x, y, z};
    };
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      const aiMesh& mesh = *scene->mMeshes[node.mMeshes[i]];
      std::vector<P3> placed(mesh.mNumVertices);
      for (unsigned v = 0; v < mesh.mNumVertices; ++v)
        placed[v] = place(mesh.mVertices[v]);
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices == 3)
          triangles.push_back(
              {{placed[face.mIndices[0]], placed[face.mIndices[1]], placed[face.mIndices[2]]}});
      }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
      self(self, *node.mChildren[c], m);
  };
  add_node(add_node, *scene->mRootNode, frame.undo);
  if (triangles.empty())
    fail(model, "the model has no triangles");
  return triangles;
}

// The rings as the bounded child hands them over: CBOR keeps every double bit for bit.
std::string rings_to_bytes(const std::vector<Ring>& rings) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& ring : rings) {
    nlohmann::json flat = nlohmann::json::array();
    for (const auto& p : ring) {
      flat.push_back(p.x);
      flat.push_back(p.y);
    }
    j.push_back(std::move(flat));
  }
  const std::vector<std::uint8_t> cbor = nlohmann::json::to_cbor(j);
  return {cbor.begin(), cbor.end()};
}

std::vector<Ring> rings_from_bytes(const std::string& bytes) {
  std::vector<Ring> rings;
  for (const auto& flat : nlohmann::json::from_cbor(bytes)) {
    Ring ring;
    for (std::size_t i = 0; i + 1 < flat.size(); i += 2)
      ring.push_back({flat[i].get<double>(), flat[i + 1].get<double>()});
    rings.push_back(std::move(ring));
  }
  return rings;
}

// The mesh as the bounded child hands it over: CBOR keeps every double bit for bit.
std::string mesh_to_bytes(const ModelMesh& mesh) {
  std::vector<double> flat{mesh.floor};
  flat.reserve(1 + 9 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (const auto& p : t.p)
      flat.insert(flat.end(), {p.x, p.y, p.z});
  }
  const std::vector<std::uint8_t> cbor = nlohmann::json::to_cbor(nlohmann::json(flat));
  return {cbor.begin(), cbor.end()};
}

ModelMesh mesh_from_bytes(const std::string& bytes) {
  const auto flat = nlohmann::json::from_cbor(bytes).get<std::vector<double>>();
  ModelMesh mesh{.triangles = {}, .floor = flat.at(0)};
  for (std::size_t i = 1; i + 8 < flat.size(); i += 9) {
    mesh.triangles.push_back({{{flat[i], flat[i + 1], flat[i + 2]},
                               {flat[i + 3], flat[i + 4], flat[i + 5]},
                               {flat[i + 6], flat[i + 7], flat[i + 8]}}});
  }
  return mesh;
}

void check_options(const fs::path& model, const ModelImportOptions& options) {
  if (!(options.slice_height > 0) || !std::isfinite(options.slice_height))
    fail(model, "slice height must be > 0 m, got " + metres(options.slice_height));
  if (!(options.metres_per_unit > 0) || !std::isfinite(options.metres_per_unit))
    fail(model, "metres per unit must be > 0, got " + std::to_string(options.metres_per_unit));
}

ModelMesh import_model_unbounded(const fs::path& model, const ModelImportOptions& options) {
  check_options(model, options);
  ModelMesh mesh{.triangles = load_triangles(model, options),
                 .floor = std::numeric_limits<double>::infinity()};
  for (const auto& t : mesh.triangles) {
    for (const auto& p : t.p)
      mesh.floor = std::min(mesh.floor, p.z);
  }
  return mesh;
}

}  // namespace

ModelMesh import_model(const fs::path& model, const ModelImportOptions& options) {
  return mesh_from_bytes(hycar::read_within_memory_cap(model, options.memory, [&] {
    return mesh_to_bytes(import_model_unbounded(model, options));
  }));
}

std::vector<Ring> slice_model(const fs::path& model, const ModelImportOptions& options) {
  return rings_from_bytes(hycar::read_within_memory_cap(model, options.memory, [&] {
    return rings_to_bytes(slice_model_unbounded(model, options));
  }));
}

std::vector<Ring> slice_model_unbounded(const fs::path& model, const ModelImportOptions& options) {
  const ModelMesh mesh = import_model_unbounded(model, options);
  const std::string where = " at " + metres(options.slice_height) + " m above the floor";
  int open = 0;
  std::vector<Ring> rings = slice_mesh(mesh, options.slice_height, &open);
  if (rings.empty()) {
    if (open > 0) {
      fail(model, "no outline closes" + where + " (" + std::to_string(open) + " open chain" +
                      (open == 1 ? "" : "s") + "): is the model a closed surface?");
    }
    fail(model, "no geometry crosses the plane" + where);
  }
  return rings;
}

}  // namespace simrob3d
