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
#include <optional>
#include <set>
#include <string>
#include <unordered_map>

#include "hycar/core/cell_index.h"
#include "hycar/core/input_error.h"

namespace simrob3d {
namespace {

namespace fs = std::filesystem;

// Cut points closer than this are one point: far below any wall thickness, far above the
// rounding of float model coordinates (about 1e-7 m at a few metres).
constexpr double kWeld = 1e-6;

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
    // In double: float sums would round a model far from its origin by more than kWeld.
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

// Cut points merged within kWeld: a grid of kWeld cells, each point looked up in its cell's
// neighbourhood so that two nearly equal points on either side of a cell border still meet.
class Welder {
 public:
  std::uint32_t add(double x, double y) {
    const std::int64_t cx = hycar::cell_index(x, kWeld);
    const std::int64_t cy = hycar::cell_index(y, kWeld);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end())
          continue;
        for (const auto id : it->second) {
          if (std::fabs(points_[id].x - x) <= kWeld && std::fabs(points_[id].y - y) <= kWeld)
            return id;
        }
      }
    }
    const auto id = static_cast<std::uint32_t>(points_.size());
    points_.push_back({x, y});
    cells_[key(cx, cy)].push_back(id);
    return id;
  }
  const std::vector<mrpt::math::TPoint2D>& points() const { return points_; }

 private:
  static std::uint64_t key(std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull) ^
           static_cast<std::uint64_t>(cy);
  }
  std::vector<mrpt::math::TPoint2D> points_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

struct Segment {
  std::uint32_t from, to;
};

bool lex_less(const P3& a, const P3& b) {
  if (a.x != b.x)
    return a.x < b.x;
  if (a.y != b.y)
    return a.y < b.y;
  return a.z < b.z;
}

// Where an edge with one end above and one below the plane meets it. The ends are taken in a
// fixed order so that the two triangles sharing the edge compute the very same point, and a
// vertex lying on the plane is returned exactly.
mrpt::math::TPoint2D cut(P3 a, P3 b, double z0) {
  if (lex_less(b, a))
    std::swap(a, b);
  if (a.z == z0)
    return {a.x, a.y};
  if (b.z == z0)
    return {b.x, b.y};
  const double t = (z0 - a.z) / (b.z - a.z);
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

// Cuts every triangle with z = z0. A vertex on the plane counts as above it (the plane is
// lowered by an infinitesimal), so each vertex is on exactly one side, each triangle is cut
// along at most one segment, and the segments of a closed surface meet end to end. Segments
// run with the triangle's front on their right: counter-clockwise around a solid.
std::vector<Segment> cut_all(const std::vector<Triangle>& triangles, double z0, Welder& welder) {
  std::vector<Segment> segments;
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& t : triangles) {
    bool above[3];
    int n_above = 0;
    for (int i = 0; i < 3; ++i) {
      above[i] = t.p[i].z >= z0;
      n_above += above[i];
    }
    if (n_above == 0 || n_above == 3)
      continue;
    // Walking the edges in winding order: the edge going down gives the start, the edge going
    // back up gives the end.
    mrpt::math::TPoint2D down{}, up{};
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if (above[i] && !above[j])
        down = cut(t.p[i], t.p[j], z0);
      else if (!above[i] && above[j])
        up = cut(t.p[i], t.p[j], z0);
    }
    const std::uint32_t a = welder.add(down.x, down.y);
    const std::uint32_t b = welder.add(up.x, up.y);
    // A triangle touching the plane at one vertex cuts a point, not a segment; the same
    // segment twice (a duplicated face) would only make a zero-area ring.
    if (a == b || !seen.emplace(a, b).second)
      continue;
    segments.push_back({a, b});
  }
  return segments;
}

// Chains segments into closed rings. At a vertex where several rings meet (solids touching at a
// corner) the walk takes the sharpest left turn, which keeps it on the boundary of the solid it
// is going round; a face wound the wrong way is followed backwards when nothing else continues
// the chain.
class Chainer {
 public:
  Chainer(const std::vector<mrpt::math::TPoint2D>& points, const std::vector<Segment>& segments)
      : points_(points), segments_(segments), used_(segments.size(), false) {
    out_.resize(points.size());
    in_.resize(points.size());
    for (std::uint32_t s = 0; s < segments.size(); ++s) {
      out_[segments[s].from].push_back(s);
      in_[segments[s].to].push_back(s);
    }
  }

  // Closed rings as vertex ids; `open` counts the chains that could not be closed.
  std::vector<std::vector<std::uint32_t>> rings(int& open) {
    std::vector<std::vector<std::uint32_t>> result;
    open = 0;
    for (std::uint32_t s = 0; s < segments_.size(); ++s) {
      if (used_[s])
        continue;
      used_[s] = true;
      const std::uint32_t start = segments_[s].from;
      std::vector<std::uint32_t> ring{start};
      std::uint32_t prev = start, cur = segments_[s].to;
      bool closed = false;
      while (true) {
        if (cur == start) {
          closed = true;
          break;
        }
        ring.push_back(cur);
        const auto next = step(prev, cur);
        if (!next)
          break;
        prev = cur;
        cur = *next;
      }
      if (closed) {
        result.push_back(std::move(ring));
      } else {
        // Use up the rest of the chain behind the start too, so it counts once.
        std::uint32_t back = start;
        while (true) {
          const auto prior = unused_touching(back);
          if (!prior)
            break;
          back = *prior;
        }
        ++open;
      }
    }
    return result;
  }

 private:
  // The far end of the unused segment chosen to leave `cur`, arriving from `prev`.
  std::optional<std::uint32_t> step(std::uint32_t prev, std::uint32_t cur) {
    const double in_x = points_[prev].x - points_[cur].x, in_y = points_[prev].y - points_[cur].y;
    const double back_angle = std::atan2(in_y, in_x);
    std::optional<std::uint32_t> best_seg;
    std::uint32_t best_end = 0;
    double best_turn = std::numeric_limits<double>::infinity();
    auto consider = [&](std::uint32_t s, std::uint32_t end) {
      const double a = std::atan2(points_[end].y - points_[cur].y, points_[end].x - points_[cur].x);
      // Clockwise angle from the way back to the candidate; straight back is the last resort.
      double turn = back_angle - a;
      while (turn <= 0)
        turn += 2 * std::numbers::pi;
      while (turn > 2 * std::numbers::pi)
        turn -= 2 * std::numbers::pi;
      if (turn < best_turn) {
        best_turn = turn;
        best_seg = s;
        best_end = end;
      }
    };
    for (const auto s : out_[cur]) {
      if (!used_[s])
        consider(s, segments_[s].to);
    }
    if (!best_seg) {
      for (const auto s : in_[cur]) {
        if (!used_[s])
          consider(s, segments_[s].from);
      }
    }
    if (!best_seg)
      return std::nullopt;
    used_[*best_seg] = true;
    return best_end;
  }

  std::optional<std::uint32_t> unused_touching(std::uint32_t v) {
    for (const auto s : in_[v]) {
      if (!used_[s]) {
        used_[s] = true;
        return segments_[s].from;
      }
    }
    for (const auto s : out_[v]) {
      if (!used_[s]) {
        used_[s] = true;
        return segments_[s].to;
      }
    }
    return std::nullopt;
  }

  const std::vector<mrpt::math::TPoint2D>& points_;
  const std::vector<Segment>& segments_;
  std::vector<bool> used_;
  std::vector<std::vector<std::uint32_t>> out_, in_;
};

// Drops vertices that lie on the edge joining their neighbours (every triangle edge crossing a
// flat wall leaves one), so a straight wall comes out as one edge. Each dropped vertex stays
// within kWeld of the edge that replaces it, however many go in a row.
std::vector<std::uint32_t> without_collinear(std::vector<std::uint32_t> ring,
                                             const std::vector<mrpt::math::TPoint2D>& pts) {
  if (ring.size() < 3)
    return ring;
  // The lowest point is a corner of the ring's hull, so it is kept and anchors the pass.
  std::rotate(ring.begin(),
              std::min_element(ring.begin(), ring.end(),
                               [&](std::uint32_t a, std::uint32_t b) {
                                 return pts[a].x < pts[b].x ||
                                        (pts[a].x == pts[b].x && pts[a].y < pts[b].y);
                               }),
              ring.end());
  auto on_edge = [&](std::uint32_t p, std::uint32_t a, std::uint32_t c) {
    const double ex = pts[c].x - pts[a].x, ey = pts[c].y - pts[a].y;
    const double px = pts[p].x - pts[a].x, py = pts[p].y - pts[a].y;
    const double len2 = ex * ex + ey * ey;
    if (len2 == 0)
      return false;
    // Along the edge, not beyond its ends: a spike back along the same line stays.
    const double along = px * ex + py * ey;
    return along >= 0 && along <= len2 && std::fabs(px * ey - py * ex) <= kWeld * std::sqrt(len2);
  };
  std::vector<std::uint32_t> kept{ring[0]}, dropped;
  const std::size_t n = ring.size();
  for (std::size_t i = 1; i < n; ++i) {
    const std::uint32_t a = kept.back(), c = ring[(i + 1) % n];
    const bool straight =
        on_edge(ring[i], a, c) && std::all_of(dropped.begin(), dropped.end(),
                                              [&](std::uint32_t d) { return on_edge(d, a, c); });
    if (straight) {
      dropped.push_back(ring[i]);
    } else {
      kept.push_back(ring[i]);
      dropped.clear();
    }
  }
  return kept;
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

std::vector<Ring> slice_mesh(const ModelMesh& mesh, double height, int* open_chains) {
  Welder welder;
  const std::vector<Segment> segments = cut_all(mesh.triangles, mesh.floor + height, welder);
  const auto& pts = welder.points();
  int open = 0;
  const auto id_rings = Chainer(pts, segments).rings(open);
  if (open_chains != nullptr)
    *open_chains = open;

  std::vector<Ring> rings;
  std::set<std::vector<std::uint32_t>> distinct;
  for (auto ids : id_rings) {
    ids = without_collinear(std::move(ids), pts);
    if (ids.size() < 3)
      continue;
    Ring ring;
    for (const auto id : ids)
      ring.push_back(pts[id]);
    const double area = ring_area(ring);
    // A ring enclosing less than a weld cell is a sliver of a degenerate face, not geometry.
    if (std::fabs(area) <= kWeld * kWeld)
      continue;
    if (area < 0) {
      std::reverse(ring.begin(), ring.end());
      std::reverse(ids.begin(), ids.end());
    }
    // The same outline twice (a face modelled double-sided, or an object duplicated) is one.
    std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
    if (!distinct.insert(ids).second)
      continue;
    rings.push_back(std::move(ring));
  }
  return rings;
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
