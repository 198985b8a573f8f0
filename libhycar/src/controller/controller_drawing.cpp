#include "hycar/controller/controller_drawing.h"

#include <cstdio>
#include <sstream>

namespace hycar::controller {

std::string ControllerDrawing::text() const {
  std::string out;
  char buf[64];
  if (!particles.empty()) {
    out += "particles";
    for (const auto& p : particles) {
      std::snprintf(buf, sizeof buf, " %.3f %.3f;", p.x, p.y);
      out += buf;
    }
    out += '\n';
  }
  if (!left_out.empty()) {
    out += "left_out";
    for (const auto& [sensor, beam] : left_out) {
      std::snprintf(buf, sizeof buf, " %d %d;", sensor, beam);
      out += buf;
    }
    out += '\n';
  }
  return out;
}

ControllerDrawing ControllerDrawing::read(std::string_view text) {
  ControllerDrawing drawing;
  std::istringstream lines{std::string(text)};
  std::string line;
  char semicolon = 0;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string word;
    fields >> word;
    if (word == "particles") {
      for (mrpt::math::TPoint2D p; fields >> p.x >> p.y >> semicolon;)
        drawing.particles.push_back(p);
    } else if (word == "left_out") {
      for (std::pair<int, int> r; fields >> r.first >> r.second >> semicolon;)
        drawing.left_out.push_back(r);
    }
  }
  return drawing;
}

}  // namespace hycar::controller
