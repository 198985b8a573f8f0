#include "simrob3d/drawing_log.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "hycar/core/atomic_file.h"
#include "hycar/core/input_error.h"

namespace simrob3d {
namespace {

using mrpt::math::TPoint2D;

void put_points(std::string& out, const char* tag, const std::vector<TPoint2D>& points) {
  if (points.empty())
    return;
  out += tag;
  out += ' ' + std::to_string(points.size());
  char buf[64];
  for (const auto& p : points) {
    // Tenths of a millimetre: finer than any map's cell, and the file stays small.
    std::snprintf(buf, sizeof buf, " %.4f %.4f", p.x, p.y);
    out += buf;
  }
  out += '\n';
}

// Reads the `K x y ...` after a tag, K points, the whole of the line.
std::vector<TPoint2D> points_of(std::istringstream& in) {
  std::size_t n = 0;
  if (!(in >> n) || n > (std::size_t{1} << 24))
    throw std::runtime_error("a point count");
  std::vector<TPoint2D> points(n);
  for (auto& p : points) {
    if (!(in >> p.x >> p.y))
      throw std::runtime_error(std::to_string(n) + " points");
  }
  return points;
}

std::string rest_of(std::istringstream& in) {
  std::string s;
  std::getline(in >> std::ws, s);
  return s;
}

}  // namespace

void DrawingLog::add(const CycleRecord& cycle, const World&, const FrameDrawing& drawing) {
  text_ += "cycle " + std::to_string(cycle.cycle) + '\n';
  char buf[96];
  for (const FigureLayer& layer : drawing.layers) {
    std::snprintf(buf, sizeof buf, "layer %d %d %d %.6g ", layer.bgr[0], layer.bgr[1], layer.bgr[2],
                  layer.cell_size);
    text_ += buf + layer.label + '\n';
    for (const auto& line : layer.lines)
      put_points(text_, "line", line);
    put_points(text_, "markers", layer.markers);
    put_points(text_, "cells", layer.cells);
  }
  for (const std::string& caption : drawing.captions)
    text_ += "caption " + caption + '\n';
  if (!drawing.left_out.empty()) {
    text_ += "left_out " + std::to_string(drawing.left_out.size());
    for (const auto& [id, beam] : drawing.left_out)
      text_ += ' ' + std::to_string(id) + ' ' + std::to_string(beam);
    text_ += '\n';
  }
}

void DrawingLog::finish_into(const std::filesystem::path& dir) {
  hycar::write_atomically(dir / "drawing.txt", [&](std::ostream& o) { o << text_; });
}

std::map<int, FrameDrawing> read_drawing_log(const std::filesystem::path& file) {
  std::map<int, FrameDrawing> out;
  std::ifstream in(file);
  if (!in)
    return out;
  FrameDrawing* drawing = nullptr;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    try {
      if (tag == "cycle") {
        int cycle = -1;
        if (!(words >> cycle) || cycle < 0)
          throw std::runtime_error("a cycle number");
        drawing = &out[cycle];
        continue;
      }
      if (!drawing)
        throw std::runtime_error("'cycle N' first");
      if (tag == "layer") {
        FigureLayer layer;
        int b = 0, g = 0, r = 0;
        if (!(words >> b >> g >> r >> layer.cell_size))
          throw std::runtime_error("a colour and a cell size");
        layer.bgr[0] = static_cast<unsigned char>(b);
        layer.bgr[1] = static_cast<unsigned char>(g);
        layer.bgr[2] = static_cast<unsigned char>(r);
        layer.label = rest_of(words);
        drawing->layers.push_back(std::move(layer));
      } else if (tag == "line" || tag == "markers" || tag == "cells") {
        if (drawing->layers.empty())
          throw std::runtime_error("a layer before its points");
        auto points = points_of(words);
        FigureLayer& layer = drawing->layers.back();
        if (tag == "line")
          layer.lines.push_back(std::move(points));
        else if (tag == "markers")
          layer.markers = std::move(points);
        else
          layer.cells = std::move(points);
      } else if (tag == "caption") {
        drawing->captions.push_back(rest_of(words));
      } else if (tag == "left_out") {
        std::size_t n = 0;
        if (!(words >> n))
          throw std::runtime_error("a count");
        for (std::size_t i = 0; i < n; ++i) {
          int id = 0, beam = 0;
          if (!(words >> id >> beam))
            throw std::runtime_error(std::to_string(n) + " sensor and beam pairs");
          drawing->left_out.emplace_back(id, beam);
        }
      } else {
        throw std::runtime_error("cycle, layer, line, markers, cells, caption or left_out");
      }
    } catch (const std::runtime_error& e) {
      throw hycar::InputError({.file = file.string(), .line = number},
                              std::string("not a drawing log line: expected ") + e.what());
    }
  }
  return out;
}

}  // namespace simrob3d
