#pragma once

#include <mrpt/math/TPoint2D.h>

#include <string>
#include <vector>

namespace hycar::maps {

struct DxfDrawing;
struct DxfOptions;

// One of the separate drawings a file may hold side by side: the floors of a school, the plan,
// sections and elevations of a house, two layouts of a hall. A view is a cluster of wall lines
// no line of which comes within 1 m of another cluster's and whose extent overlaps no other's,
// a building across (3 m or more along its longer side); smaller clusters (a legend, a north
// arrow) are no views, and go with the view chosen only where its extent holds them.
struct DrawingView {
  mrpt::math::TPoint2D min, max;
  double wall_length = 0;  // m of wall lines in it
  int doors = 0;           // doors of the drawing (swings, door lines) within its extent

  double area() const { return (max.x - min.x) * (max.y - min.y); }
  std::string describe() const;  // "24.1 x 7.2 m at (0.0, 0.0), 9 doors"
};

// The views of the drawing in reading order (rows of top edges within 5 m, from the top; left
// to right), as [dxf] view
// numbers them from 1; a drawing of one building has one.
std::vector<DrawingView> find_views(const DxfDrawing& drawing);

// Keeps of the drawing only what lies in its view: [dxf] view K (from 1) when set; else the
// largest view when the file holds one, or when the largest is at least twice the area of the
// next and shows as many doors as any other (a sheet's elevations may be larger than its plan),
// with a warning that lists the others. A file of several views of like size (five floors
// of one school) is refused in one line that lists them and asks for [dxf] view or --view.
void choose_view(DxfDrawing& drawing, const DxfOptions& options);

}  // namespace hycar::maps
