#pragma once

// The model importer's tests' shared pieces: blueprints and their footprints, measures of how
// far two sets of rings differ, and small OBJ worlds written by hand. Inline, in a namespace of
// their own, since the test executables are unity builds.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>
#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "hycar/maps/dxf_drawing.h"
#include "hycar/maps/maps_config.h"
#include "hycar/maps/polygon_map.h"
#include "simrob3d/extrude_map.h"
#include "simrob3d/model_import.h"
#include "simrob3d/ring.h"
#include "simrob3d/scenario.h"
#include "support/blueprints.h"
#include "support/temp_dir.h"

namespace hycar::test::slicing {

using simrob3d::ModelImportOptions;
using simrob3d::Ring;
using simrob3d::slice_model;
using simrob3d::slice_model_unbounded;
using simrob3d::UpAxis;
using simrob3d::WorldOptions;

namespace fs = std::filesystem;
using V3 = std::array<double, 3>;
using Tri = std::array<V3, 3>;

inline const fs::path kTrinityDxf = fs::path(HYCAR_SOURCE_DIR) / "maps" / "trinity.dxf";
inline const fs::path kTrinity3ds = fs::path(HYCAR_SOURCE_DIR) / "maps" / "trinity.3ds";

inline hycar::maps::PolygonMap blueprint(const fs::path& dxf) {
  const auto options = hycar::maps::MapsConfig::load(hycar::config::ConfigFile()).dxf;
  return hycar::maps::PolygonMap::from_drawing(hycar::maps::read_dxf(dxf, options), options);
}

// The walls' outlines in the blueprint: its outside extent and every outline of free space.
inline std::vector<Ring> footprint(const hycar::maps::PolygonMap& map) {
  const auto lo = map.min_corner(), hi = map.max_corner();
  std::vector<Ring> rings{{{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}}};
  for (const auto& poly : map.free_space()) {
    rings.emplace_back(poly.outer.begin(), poly.outer.end());
    for (const auto& h : poly.holes)
      rings.emplace_back(h.begin(), h.end());
  }
  return rings;
}

inline double point_segment_distance(const mrpt::math::TPoint2D& p, const mrpt::math::TPoint2D& a,
                                     const mrpt::math::TPoint2D& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

struct Deviation {
  double max = 0, mean = 0;
};

// How far the outlines `from` stray from the outlines `to`: points every 5 mm along every edge
// of `from` (its vertices included), each measured to the nearest edge of `to`.
inline Deviation deviation(const std::vector<Ring>& from, const std::vector<Ring>& to) {
  Deviation d;
  std::size_t n = 0;
  for (const auto& ring : from) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const auto& a = ring[i];
      const auto& b = ring[(i + 1) % ring.size()];
      const int steps =
          std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.005)));
      for (int s = 0; s < steps; ++s) {
        const double t = static_cast<double>(s) / steps;
        const mrpt::math::TPoint2D p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        double best = std::numeric_limits<double>::infinity();
        for (const auto& other : to) {
          for (std::size_t j = 0; j < other.size(); ++j)
            best =
                std::min(best, point_segment_distance(p, other[j], other[(j + 1) % other.size()]));
        }
        d.max = std::max(d.max, best);
        d.mean += best;
        ++n;
      }
    }
  }
  d.mean = n ? d.mean / static_cast<double>(n) : 0.0;
  return d;
}

inline std::vector<double> sorted_abs_areas(const std::vector<Ring>& rings) {
  std::vector<double> a;
  for (const auto& r : rings)
    a.push_back(std::fabs(simrob3d::ring_area(r)));
  std::sort(a.begin(), a.end());
  return a;
}

inline double total_perimeter(const std::vector<Ring>& rings) {
  double p = 0;
  for (const auto& r : rings)
    p += simrob3d::ring_perimeter(r);
  return p;
}

// Both the blueprint's outlines and the model's, in both directions, within `tolerance`; the
// rings pair up one to one by area.
inline void require_same_footprint(const std::vector<Ring>& sliced,
                                   const std::vector<Ring>& expected, double tolerance) {
  REQUIRE(sliced.size() == expected.size());
  const auto a = sorted_abs_areas(sliced), b = sorted_abs_areas(expected);
  for (std::size_t i = 0; i < a.size(); ++i)
    CHECK(a[i] == Approx(b[i]).margin(tolerance * total_perimeter(expected)));
  CHECK(total_perimeter(sliced) == Approx(total_perimeter(expected)).margin(8 * tolerance));
  const Deviation model_to_map = deviation(sliced, expected);
  const Deviation map_to_model = deviation(expected, sliced);
  CHECK(model_to_map.max <= tolerance);
  CHECK(map_to_model.max <= tolerance);
  CHECK(model_to_map.mean <= tolerance);
  CHECK(map_to_model.mean <= tolerance);
}

// A triangle soup written as Wavefront OBJ by hand, so the importer is checked against a file
// that none of our own code produced. World coordinates are in metres, Z up; the file gets them
// in `units_per_m` and, when asked, Y up.
inline void write_obj(const fs::path& path, const std::vector<Tri>& tris, double units_per_m,
                      bool y_up) {
  std::ofstream out(path);
  out << "# test fixture\n";
  for (const auto& t : tris) {
    for (const auto& p : t) {
      const double x = p[0] * units_per_m, y = p[1] * units_per_m, z = p[2] * units_per_m;
      if (y_up)
        out << "v " << x << " " << z << " " << -y << "\n";
      else
        out << "v " << x << " " << y << " " << z << "\n";
    }
  }
  for (std::size_t i = 0; i < tris.size(); ++i)
    out << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
}

// An axis-aligned box as twelve triangles facing out.
inline std::vector<Tri> box(V3 lo, V3 hi) {
  auto corner = [&](int i) {
    return V3{i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]};
  };
  static constexpr int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Tri> tris;
  for (const auto& q : kQuads) {
    tris.push_back({corner(q[0]), corner(q[1]), corner(q[2])});
    tris.push_back({corner(q[0]), corner(q[2]), corner(q[3])});
  }
  return tris;
}

inline std::vector<Tri> operator+(std::vector<Tri> a, const std::vector<Tri>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

inline std::vector<Tri> flipped(std::vector<Tri> tris) {
  for (auto& t : tris)
    std::swap(t[1], t[2]);
  return tris;
}

struct Bounds {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};

inline Bounds bounds(const std::vector<Ring>& rings) {
  Bounds b;
  for (const auto& r : rings) {
    for (const auto& p : r) {
      b.x0 = std::min(b.x0, p.x);
      b.y0 = std::min(b.y0, p.y);
      b.x1 = std::max(b.x1, p.x);
      b.y1 = std::max(b.y1, p.y);
    }
  }
  return b;
}

inline bool all_counter_clockwise(const std::vector<Ring>& rings) {
  return std::all_of(rings.begin(), rings.end(),
                     [](const Ring& r) { return simrob3d::ring_area(r) > 0; });
}

inline std::string slice_error(const fs::path& model, const ModelImportOptions& options) {
  try {
    slice_model(model, options);
  } catch (const hycar::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace hycar::test::slicing
