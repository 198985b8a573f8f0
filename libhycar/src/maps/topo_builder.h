#pragma once

// The topological map's builder, private to maps: free space, doors and room outlines in a
// constrained Delaunay triangulation, rooms flooded between them, rooms cut into regions
// (topo_builder.cpp), and the regions, their edges and the grid's cells emitted
// (topo_builder_regions.cpp).

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <cstdint>
#include <map>
#include <vector>

#include "hycar/maps/grid_map.h"
#include "hycar/maps/polygon_map.h"
#include "hycar/maps/topo_map.h"

namespace hycar::maps::topo_build {

using Kernel = CGAL::Epeck;
struct FaceInfo {
  int nesting = -1;  // number of free-space boundaries crossed from outside: odd is inside
  int room = -1;
  int piece = -1;
};
using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_intersections_tag>;
using Cdtp = CGAL::Constrained_triangulation_plus_2<Cdt>;
using KPoint = Kernel::Point_2;
using VH = Cdtp::Vertex_handle;
using FH = Cdtp::Face_handle;
using mrpt::math::TPoint2D;

enum class ConstraintKind { Boundary, Door, Cut };

inline double to_d(const Kernel::FT& v) {
  return CGAL::to_double(v);
}
inline TPoint2D to_t(const KPoint& p) {
  return {to_d(p.x()), to_d(p.y())};
}

class Builder {
 public:
  Builder(const PolygonMap& map, const GridMap& grid, const TopoOptions& options)
      : map_(map), grid_(grid), options_(options) {}

  TopoMap run(std::vector<Region>& regions, std::vector<RegionEdge>& edges,
              std::vector<std::int32_t>& cells) {
    insert_constraints();
    mark_domain();
    find_rooms();
    drop_degenerate_rooms();
    make_pieces();
    if (options_.decomposition == Decomposition::Convex)
      merge_convex();
    merge_small_pieces();
    emit_regions(regions);
    emit_edges(regions, edges);
    assign_cells(regions, cells);
    return {};
  }

 private:
  bool inside(FH f) const { return !cdt_.is_infinite(f) && f->info().nesting % 2 == 1; }

  std::vector<ConstraintKind> kinds_of(FH f, int i) const {
    std::vector<ConstraintKind> kinds;
    if (!cdt_.is_constrained({f, i}))
      return kinds;
    const VH va = f->vertex(Cdtp::cw(i)), vb = f->vertex(Cdtp::ccw(i));
    for (auto ctx : cdt_.contexts(va, vb)) {
      const auto it = kind_.find(ctx.id());
      if (it != kind_.end())
        kinds.push_back(it->second);
    }
    return kinds;
  }
  bool is_boundary(FH f, int i) const;
  bool separates_rooms(FH f, int i) const { return !kinds_of(f, i).empty(); }
  bool is_door(FH f, int i) const {
    const auto k = kinds_of(f, i);
    return std::find(k.begin(), k.end(), ConstraintKind::Door) != k.end();
  }

  void insert_ring(const mrpt::math::TPolygon2D& ring, ConstraintKind kind);

  void insert_constraints();

  // Flood fill from the outside: crossing a free-space boundary enters or leaves free space;
  // crossing a door or room outline does not.
  void mark_domain();

  void find_rooms();

  // A room of no area is the sliver between a door's line, exact, and the free-space boundary
  // beside it, rounded to doubles: a wide gap closed across a wall drawn at an angle left one
  // along the door, a region of its own that a robot could be sent to. Such rooms are taken out
  // of the free domain (their cells go to the room beside them) and the others renumbered.
  void drop_degenerate_rooms();

  struct Piece {
    std::vector<VH> cycle;  // counter-clockwise
    int room = 0;
    bool alive = true;
  };

  void make_pieces();

  int find(int p) { return parent_[p] == p ? p : parent_[p] = find(parent_[p]); }

  // P and Q glued along their shared edge; the collinear spikes left where they share more than
  // one edge are folded away.
  static std::vector<VH> glue(const std::vector<VH>& p, const std::vector<VH>& q, VH u, VH v) {
    auto edge_at = [](const std::vector<VH>& c, VH from, VH to) {
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (c[i] == from && c[(i + 1) % c.size()] == to)
          return i;
      }
      return std::size_t{0};
    };
    const std::size_t iu = edge_at(p, u, v);
    const std::size_t qu = edge_at(q, v, u) + 1;
    std::vector<VH> out;
    const std::size_t np = p.size(), nq = q.size();
    // In P the edge runs u -> v; walk P from v round to u, then Q from u round to v.
    for (std::size_t k = 1; k <= np; ++k)
      out.push_back(p[(iu + k) % np]);
    for (std::size_t k = 1; k + 1 < nq; ++k)
      out.push_back(q[(qu + k) % nq]);
    bool changed = true;
    while (changed && out.size() > 3) {
      changed = false;
      for (std::size_t i = 0; i < out.size() && out.size() > 3; ++i) {
        const std::size_t prev = (i + out.size() - 1) % out.size();
        const std::size_t next = (i + 1) % out.size();
        if (out[prev] == out[next]) {
          out.erase(out.begin() + static_cast<long>(std::max(i, next)));
          out.erase(out.begin() + static_cast<long>(std::min(i, next)));
          changed = true;
          break;
        }
      }
    }
    return out;
  }

  static bool simple(const std::vector<VH>& c);

  // Convex up to `tolerance`: the convex hull exceeds the polygon by at most that fraction of
  // its area, so the notch a doorway leaves in a room wall does not split the room.
  bool nearly_convex(const std::vector<VH>& c) const;

  // Hertel-Mehlhorn: drop triangulation diagonals while the two parts they separate stay
  // convex together. Long diagonals go first, so the cuts that survive are short ones: the
  // narrow passages a person would call doorways.
  void merge_convex();

  void unite(int keep, int gone, std::vector<VH> cycle);

  double piece_area(const Piece& p) const;

  // In "rooms" mode every room is one piece; in "convex" mode only the slivers below
  // min_region_area are folded into the neighbour they share most boundary with.
  void merge_small_pieces();

  void emit_regions(std::vector<Region>& regions);

  int region_of_face(FH f);

  void emit_edges(const std::vector<Region>& regions, std::vector<RegionEdge>& edges);

  // Each free cell goes to the region its centre lies in; cells on a region border that the
  // rasteriser gave to nobody take the region of the nearest labelled free cell.
  void assign_cells(std::vector<Region>& regions, std::vector<std::int32_t>& cells);

  const PolygonMap& map_;
  const GridMap& grid_;
  const TopoOptions& options_;
  Cdtp cdt_;
  std::map<Cdtp::Constraint_id, ConstraintKind> kind_;
  std::vector<FH> faces_;
  int room_count_ = 0;
  std::vector<Piece> pieces_;
  std::vector<int> parent_;
  std::vector<int> piece_region_;
};

}  // namespace hycar::maps::topo_build
