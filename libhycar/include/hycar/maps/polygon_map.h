#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPolygon2D.h>
#include <mrpt/math/TSegment2D.h>

#include <string>
#include <vector>

#include "hycar/maps/door.h"
#include "hycar/maps/map_label.h"
#include "hycar/maps/polygon_with_holes.h"
#include "hycar/maps/wall_style.h"

namespace hycar::maps {

struct DxfDrawing;
struct DxfOptions;

// The polygonal view of the environment (paper §2.1.1): free space as polygons with holes, in
// metres, with what the blueprint says about it (wall segments, doors, labels, room outlines).
// Read-only once built.
class PolygonMap {
 public:
  PolygonMap() = default;
  PolygonMap(std::vector<PolygonWithHoles> free_space, std::vector<Door> doors = {},
             std::vector<MapLabel> labels = {},
             std::vector<mrpt::math::TPolygon2D> region_outlines = {});

  // Free space from a drawing, computed with CGAL; throws InputError when the walls enclose
  // none.
  static PolygonMap from_drawing(const DxfDrawing& drawing, const DxfOptions& options);

  const std::vector<PolygonWithHoles>& free_space() const { return free_space_; }
  const std::vector<Door>& doors() const { return doors_; }
  const std::vector<MapLabel>& labels() const { return labels_; }
  const std::vector<mrpt::math::TPolygon2D>& region_outlines() const { return region_outlines_; }
  // How from_drawing read each wall layer (empty for a map not made from a drawing).
  const std::vector<LayerWallStyle>& wall_styles() const { return wall_styles_; }
  // The sides of the building the walls left open, closed by from_drawing (see open_sides).
  const std::vector<mrpt::math::TSegment2D>& open_sides() const { return open_sides_; }

  // Every edge between free and occupied space: what range sensors see.
  std::vector<mrpt::math::TSegment2D> boundary_segments() const;

  double free_area() const;
  mrpt::math::TPoint2D min_corner() const { return min_; }
  mrpt::math::TPoint2D max_corner() const { return max_; }
  bool is_free(const mrpt::math::TPoint2D& p) const;

 private:
  std::vector<PolygonWithHoles> free_space_;
  std::vector<Door> doors_;
  std::vector<MapLabel> labels_;
  std::vector<mrpt::math::TPolygon2D> region_outlines_;
  std::vector<LayerWallStyle> wall_styles_;
  std::vector<mrpt::math::TSegment2D> open_sides_;
  mrpt::math::TPoint2D min_{0, 0};
  mrpt::math::TPoint2D max_{0, 0};
};

}  // namespace hycar::maps
