#include "map_drawing.h"

#include <cmath>
#include <utility>

namespace map_drawing {

void add_dimension(hycar::maps::DxfWriter& dxf, double x0, double y0, double x1, double y1,
                   double offset, const std::string& text) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const double dx = (x1 - x0) / len, dy = (y1 - y0) / len;
  const double nx = -dy * std::copysign(1.0, offset), ny = dx * std::copysign(1.0, offset);
  const double d = std::abs(offset);
  for (const auto& [px, py] : {std::pair{x0, y0}, std::pair{x1, y1}}) {
    dxf.line("A-DIMS", px + nx * 150, py + ny * 150, px + nx * (d + 300), py + ny * (d + 300));
    const double qx = px + nx * d, qy = py + ny * d;
    dxf.line("A-DIMS", qx - 106 * (dx + nx), qy - 106 * (dy + ny), qx + 106 * (dx + nx),
             qy + 106 * (dy + ny));
  }
  dxf.line("A-DIMS", x0 + nx * d, y0 + ny * d, x1 + nx * d, y1 + ny * d);
  constexpr double kHeight = 350;
  const double width = 0.7 * kHeight * static_cast<double>(text.size());
  const double mx = (x0 + x1) / 2 + nx * (d + 200), my = (y0 + y1) / 2 + ny * (d + 200);
  // Left of a vertical line, the text has to end at the line rather than start there.
  const double tx = nx < -0.5 ? mx - width : (nx > 0.5 ? mx : mx - width / 2);
  const double ty = ny < -0.5 ? my - kHeight : (std::abs(ny) > 0.5 ? my : my - kHeight / 2);
  dxf.text("A-DIMS", tx, ty, kHeight, text, "Notes");
}

}  // namespace map_drawing
