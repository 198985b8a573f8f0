#include "hycar/maps/topo_export.h"

#include <nlohmann/json.hpp>
#include <opencv2/freetype.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <stdexcept>

#include "hycar/core/atomic_file.h"
#include "hycar/core/version.h"
#include "hycar/maps/grid_map.h"
#include "hycar/maps/topo_map.h"

namespace hycar::maps {
namespace {

nlohmann::json point(const mrpt::math::TPoint2D& p) {
  return nlohmann::json::array({p.x, p.y});
}

std::string dot_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out;
}

// Pastel colours that stay apart for neighbouring ids.
cv::Scalar region_colour(int id) {
  const double hue = std::fmod(id * 0.618033988749895, 1.0) * 180.0;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 70, 245)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const auto c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

// The labels are UTF-8 (decoded from the drawing's code page): OpenCV's Hershey fonts have ASCII
// only and draw "Fællesrum" as "F??llesrum", so they are drawn with FreeType in DejaVu Sans, of
// Debian's fonts-dejavu-core. HYCAR_LABEL_FONT names another TrueType file.
constexpr const char* kLabelFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

std::string label_font_path() {
  const char* chosen = std::getenv("HYCAR_LABEL_FONT");
  return chosen && *chosen ? chosen : kLabelFont;
}

// A missing font is refused at once, in one line, rather than labels drawn as boxes or not at
// all: a picture without its room names would pass for a drawing without labels.
cv::Ptr<cv::freetype::FreeType2> load_label_font() {
  const std::string path = label_font_path();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error("cannot draw the region labels: no font file " + path +
                             " (install fonts-dejavu-core, or set HYCAR_LABEL_FONT)");
  }
  auto font = cv::freetype::createFreeType2();
  try {
    font->loadFontData(path, 0);
  } catch (const cv::Exception&) {
    throw std::runtime_error("cannot draw the region labels: " + path +
                             " is no font FreeType reads");
  }
  return font;
}

}  // namespace

void save_topo_json(const TopoMap& topo, const GridMap& grid, const std::string& source,
                    const std::filesystem::path& path) {
  nlohmann::json j;
  j["format"] = "hycar-topo";
  j["version"] = 1;
  j["generator"] = std::string("hycar ") + kVersion;
  j["source"] = source;
  j["units"] = "m";
  j["robot_radius"] = grid.robot_radius();
  j["grid"] = {{"resolution", grid.resolution()},
               {"x_min", grid.x_min()},
               {"y_min", grid.y_min()},
               {"width", grid.width()},
               {"height", grid.height()}};
  auto& regions = j["regions"] = nlohmann::json::array();
  // Cells as runs along rows: [cy, first cx, length].
  std::vector<nlohmann::json> runs(topo.regions().size(), nlohmann::json::array());
  for (int cy = 0; cy < grid.height(); ++cy) {
    int cx = 0;
    while (cx < grid.width()) {
      const int id = topo.region_of_cell(grid.index(cx, cy));
      int end = cx + 1;
      while (end < grid.width() && topo.region_of_cell(grid.index(end, cy)) == id)
        ++end;
      if (id >= 0)
        runs[static_cast<std::size_t>(id)].push_back({cy, cx, end - cx});
      cx = end;
    }
  }
  for (const auto& r : topo.regions()) {
    nlohmann::json poly = nlohmann::json::array();
    for (const auto& p : r.polygon)
      poly.push_back(point(p));
    regions.push_back({{"id", r.id},
                       {"label", r.label},
                       {"room", r.room},
                       {"polygon", poly},
                       {"area", r.area},
                       {"centroid", point(r.centroid)},
                       {"cell_count", r.cell_count},
                       {"cells", runs[static_cast<std::size_t>(r.id)]}});
  }
  auto& edges = j["edges"] = nlohmann::json::array();
  for (const auto& e : topo.edges()) {
    nlohmann::json portals = nlohmann::json::array();
    for (const auto& p : e.portals) {
      portals.push_back({{"a", point(p.segment.point1)},
                         {"b", point(p.segment.point2)},
                         {"width", p.width},
                         {"door", p.door},
                         {"traversable", p.traversable}});
    }
    edges.push_back({{"from", e.from},
                     {"to", e.to},
                     {"weight", e.weight},
                     {"traversable", e.traversable},
                     {"portals", portals}});
  }
  write_atomically(path, [&](std::ostream& out) { out << j.dump(1) << "\n"; });
}

void save_topo_dot(const TopoMap& topo, const std::filesystem::path& path) {
  write_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(6) << "graph topology {\n  node [shape=box, style=rounded];\n";
    for (const auto& r : topo.regions()) {
      out << "  r" << r.id << " [label=\"" << dot_escape(r.label) << "\\n"
          << r.area << " m²\", pos=\"" << r.centroid.x << "," << r.centroid.y << "!\"];\n";
    }
    for (const auto& e : topo.edges()) {
      out << "  r" << e.from << " -- r" << e.to << " [label=\"" << e.weight << " m, "
          << e.portals.front().width << " m wide\"" << (e.traversable ? "" : ", style=dashed")
          << "];\n";
    }
    out << "}\n";
  });
}

void save_topo_png(const TopoMap& topo, const GridMap& grid, const std::filesystem::path& path) {
  const auto font = load_label_font();
  // Small grids are scaled up so that labels stay legible.
  const int scale =
      std::max(1, static_cast<int>(std::ceil(1000.0 / std::max(grid.width(), grid.height()))));
  const int w = grid.width() * scale, h = grid.height() * scale;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(60, 60, 60));
  std::vector<cv::Scalar> colours;
  for (const auto& r : topo.regions())
    colours.push_back(region_colour(r.id));
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      const int id = topo.region_of_cell(grid.index(cx, cy));
      if (id < 0)
        continue;
      const int row = (grid.height() - 1 - cy) * scale;
      cv::rectangle(img, cv::Rect(cx * scale, row, scale, scale),
                    colours[static_cast<std::size_t>(id)], cv::FILLED);
    }
  }
  auto px = [&](const mrpt::math::TPoint2D& p) {
    return cv::Point(
        static_cast<int>(std::lround((p.x - grid.x_min()) / grid.resolution() * scale)),
        static_cast<int>(std::lround(h - (p.y - grid.y_min()) / grid.resolution() * scale)));
  };
  const int thick = std::max(1, w / 600);
  for (const auto& r : topo.regions()) {
    std::vector<cv::Point> ring;
    for (const auto& p : r.polygon)
      ring.push_back(px(p));
    cv::polylines(img, ring, true, cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
  }
  for (const auto& e : topo.edges()) {
    const auto& a = topo.regions()[static_cast<std::size_t>(e.from)].centroid;
    const auto& b = topo.regions()[static_cast<std::size_t>(e.to)].centroid;
    const auto& portal = e.portals.front();
    const mrpt::math::TPoint2D m{(portal.segment.point1.x + portal.segment.point2.x) / 2,
                                 (portal.segment.point1.y + portal.segment.point2.y) / 2};
    cv::line(img, px(a), px(m), cv::Scalar(120, 60, 0), 1, cv::LINE_AA);
    cv::line(img, px(m), px(b), cv::Scalar(120, 60, 0), 1, cv::LINE_AA);
    for (const auto& p : e.portals) {
      // Doors in orange with their jambs dotted, cuts between parts of a room in green; a
      // portal narrower than the robot is red either way.
      const cv::Scalar colour = !p.traversable ? cv::Scalar(0, 0, 220)
                                : p.door       ? cv::Scalar(0, 140, 255)
                                               : cv::Scalar(0, 170, 0);
      cv::line(img, px(p.segment.point1), px(p.segment.point2), colour, thick + 1, cv::LINE_AA);
      if (p.door) {
        for (const auto& jamb : {p.segment.point1, p.segment.point2})
          cv::circle(img, px(jamb), thick + 2, colour, cv::FILLED, cv::LINE_AA);
      }
    }
  }
  // One caption per name, on its largest region: a room cut into parts is still one room.
  auto base_name = [](const std::string& label) {
    const auto hash = label.rfind(" #");
    return hash == std::string::npos ? label : label.substr(0, hash);
  };
  std::map<std::string, const Region*> captioned;
  for (const auto& r : topo.regions()) {
    const Region*& best = captioned[base_name(r.label)];
    if (!best || r.area > best->area)
      best = &r;
  }
  // The size the Hershey labels had (scale 0.3 to 0.6, 21 px capitals at 1), in pixels of the
  // em: DejaVu's capitals are 0.73 em high.
  const int font_px = static_cast<int>(std::lround(std::clamp(w / 2500.0, 0.3, 0.6) * 21.0 / 0.73));
  for (const auto& r : topo.regions()) {
    cv::circle(img, px(r.centroid), thick + 2, cv::Scalar(120, 60, 0), cv::FILLED, cv::LINE_AA);
  }
  for (const auto& [name, r] : captioned) {
    // Filled glyphs (thickness -1), anti-aliased, with the baseline at the point as before.
    font->putText(img, name, px(r->centroid) + cv::Point(4, -4), font_px, cv::Scalar(0, 0, 0), -1,
                  cv::LINE_AA, true);
  }
  write_atomically_via_path(path, [&](const std::filesystem::path& tmp) {
    if (!cv::imwrite(tmp.string(), img))
      throw std::runtime_error("PNG encoder failed");
  });
}

}  // namespace hycar::maps
