#include "hycar/controller/overlay_trace.h"

#include <cstdio>
#include <sstream>

namespace hycar::controller {

std::string overlay_trace(const deliberative::ObstacleOverlay* before,
                          const deliberative::ObstacleOverlay& now) {
  std::string text = std::to_string(now.obstacle_cell_count()) + " cells";
  char buf[96];
  if (!before) {
    std::snprintf(buf, sizeof buf, " grid %.6f %.6f %.6f", now.resolution(), now.x_min(),
                  now.y_min());
    text += buf;
  }
  std::string in, out;
  const std::size_t w = static_cast<std::size_t>(now.width());
  const std::size_t count = w * static_cast<std::size_t>(now.height());
  for (std::size_t i = 0; i < count; ++i) {
    const bool was = before && before->is_obstacle(i);
    if (was == now.is_obstacle(i))
      continue;
    std::snprintf(buf, sizeof buf, " %zu %zu;", i % w, i / w);
    (was ? out : in) += buf;
  }
  if (!in.empty())
    text += " in" + in;
  if (!out.empty())
    text += " out" + out;
  return text;
}

void OverlayTraceReader::read(std::string_view content) {
  std::istringstream text{std::string(content)};
  std::string word;
  text >> word >> word;  // "N cells"
  while (text >> word) {
    if (word == "grid") {
      text >> resolution_ >> x_min_ >> y_min_;
      continue;
    }
    const bool entering = word == "in";
    Cell c;
    char semicolon = 0;
    while (text >> c.first >> c.second >> semicolon) {
      if (entering) {
        cells_.insert(c);
        ever_.insert(c);
      } else {
        cells_.erase(c);
      }
    }
    text.clear();  // the next word stopped the list
  }
}

mrpt::math::TPoint2D OverlayTraceReader::centre(const Cell& c) const {
  return {x_min_ + (c.first + 0.5) * resolution_, y_min_ + (c.second + 0.5) * resolution_};
}

}  // namespace hycar::controller
