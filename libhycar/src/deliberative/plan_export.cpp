#include "hycar/deliberative/plan_export.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hycar/core/atomic_file.h"
#include "hycar/deliberative/planning_map.h"

namespace hycar::deliberative {

using mrpt::math::TPoint2D;

nlohmann::json plan_json(const PlanRecord& record, double robot_min_radius_m) {
  const Path& p = record.path;
  nlohmann::json waypoints = nlohmann::json::array();
  for (const auto& w : p.waypoints)
    waypoints.push_back({w.x, w.y});
  nlohmann::json j = {
      {"planner", record.planner},
      {"found", p.found},
      {"length_m", p.length_m},
      {"waypoints", waypoints},
      {"region_route", p.region_route},
      {"expanded_cells", p.expanded_cells >= 0 ? nlohmann::json(p.expanded_cells) : nullptr},
      {"min_clearance_m", p.found ? nlohmann::json(p.min_clearance_m) : nullptr},
      {"sharpest_turn_deg", p.sharpest_turn_deg},
      {"tightest_turn_radius_m", std::isfinite(p.tightest_radius_m) && p.found
                                     ? nlohmann::json(p.tightest_radius_m)
                                     : nullptr},
      {"reroutes", p.reroutes},
      {"whole_grid_fallback", p.whole_grid_fallback},
      {"time_ms",
       {{"dijkstra", p.time.dijkstra},
        {"reduced_grid", p.time.reduced_grid},
        {"astar", p.time.astar},
        {"smoothing", p.time.smoothing},
        {"total", p.time.total}}},
  };
  if (robot_min_radius_m > 0 && p.found) {
    j["robot_min_turn_radius_m"] = robot_min_radius_m;
    j["turns_feasible"] = p.tightest_radius_m >= robot_min_radius_m;
  }
  if (!p.found)
    j["reason"] = p.reason;
  return j;
}

namespace {

cv::Scalar pastel(int id) {
  const double hue = std::fmod(id * 0.618033988749895, 1.0) * 180.0;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 90, 235)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const auto c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

// Path colours: the first record's path in green, comparisons in orange and magenta.
const cv::Scalar kPathColours[] = {{30, 150, 0}, {0, 140, 255}, {200, 0, 200}, {120, 120, 0}};

}  // namespace

void save_plan_png(const PlanningMap& map, const ObstacleOverlay* overlay,
                   const std::vector<PlanRecord>& records, const TPoint2D& start,
                   const TPoint2D& goal, const std::filesystem::path& file) {
  const maps::GridMap& g = map.grid();
  const int scale =
      std::max(1, static_cast<int>(std::ceil(1000.0 / std::max(g.width(), g.height()))));
  const int w = g.width() * scale, h = g.height() * scale;
  // Grid, north up: walls dark, the band the robot's radius keeps it from light grey.
  cv::Mat cells(g.height(), g.width(), CV_8UC3);
  std::vector<std::uint8_t> on_route(map.topology().regions().size(), 0);
  if (!records.empty()) {
    for (int r : records.front().path.region_route)
      on_route[static_cast<std::size_t>(r)] = 1;
  }
  for (int cy = 0; cy < g.height(); ++cy) {
    auto* row = cells.ptr<cv::Vec3b>(g.height() - 1 - cy);
    for (int cx = 0; cx < g.width(); ++cx) {
      const std::size_t c = g.index(cx, cy);
      cv::Scalar colour(255, 255, 255);
      if (!g.is_free(cx, cy)) {
        colour = {70, 70, 70};
      } else if (overlay && overlay->is_obstacle(c)) {
        colour = {40, 40, 200};
      } else if (!map.passable(c, overlay)) {
        colour = {200, 200, 200};
      } else if (const int r = map.region_of_cell(c);
                 r >= 0 && on_route[static_cast<std::size_t>(r)]) {
        colour = pastel(r);
      }
      row[cx] =
          cv::Vec3b(static_cast<std::uint8_t>(colour[0]), static_cast<std::uint8_t>(colour[1]),
                    static_cast<std::uint8_t>(colour[2]));
    }
  }
  // The first record's search effort, darkened into the grid.
  if (!records.empty()) {
    for (std::uint32_t c : records.front().expanded) {
      const int cx = static_cast<int>(c % static_cast<std::uint32_t>(g.width()));
      const int cy = static_cast<int>(c / static_cast<std::uint32_t>(g.width()));
      auto& px = cells.at<cv::Vec3b>(g.height() - 1 - cy, cx);
      px = cv::Vec3b(static_cast<std::uint8_t>(px[0] * 0.75),
                     static_cast<std::uint8_t>(px[1] * 0.75),
                     static_cast<std::uint8_t>(px[2] * 0.75));
    }
  }
  cv::Mat img;
  cv::resize(cells, img, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
  const auto px = [&](const TPoint2D& p) {
    return cv::Point(static_cast<int>(std::lround((p.x - g.x_min()) / g.resolution() * scale)),
                     static_cast<int>(std::lround(h - (p.y - g.y_min()) / g.resolution() * scale)));
  };
  const int thick = std::max(2, w / 400);
  // The reduced grid's outline.
  if (!records.empty() && !records.front().reduced_cells.empty()) {
    cv::Mat mask(g.height(), g.width(), CV_8U, cv::Scalar(0));
    for (std::uint32_t c : records.front().reduced_cells) {
      const int cx = static_cast<int>(c % static_cast<std::uint32_t>(g.width()));
      const int cy = static_cast<int>(c / static_cast<std::uint32_t>(g.width()));
      mask.at<std::uint8_t>(g.height() - 1 - cy, cx) = 255;
    }
    cv::Mat big;
    cv::resize(mask, big, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(big, contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(img, contours, -1, cv::Scalar(200, 90, 0), std::max(1, thick / 2),
                     cv::LINE_AA);
  }
  for (std::size_t i = records.size(); i-- > 0;) {
    const Path& p = records[i].path;
    if (!p.found)
      continue;
    std::vector<cv::Point> line;
    for (const auto& q : p.waypoints)
      line.push_back(px(q));
    const cv::Scalar colour = kPathColours[std::min<std::size_t>(i, 3)];
    cv::polylines(img, line, false, colour, thick, cv::LINE_AA);
    for (const auto& q : line)
      cv::circle(img, q, thick, colour, cv::FILLED, cv::LINE_AA);
  }
  cv::circle(img, px(start), 3 * thick, cv::Scalar(200, 60, 0), cv::FILLED, cv::LINE_AA);
  const cv::Point gp = px(goal);
  const int arm = 3 * thick;
  cv::line(img, gp - cv::Point(arm, arm), gp + cv::Point(arm, arm), cv::Scalar(0, 0, 220), thick,
           cv::LINE_AA);
  cv::line(img, gp - cv::Point(arm, -arm), gp + cv::Point(arm, -arm), cv::Scalar(0, 0, 220), thick,
           cv::LINE_AA);
  // Legend: one line per path.
  const double font = std::clamp(w / 1800.0, 0.4, 0.7);
  int y = static_cast<int>(22 * font / 0.5);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const Path& p = records[i].path;
    char text[160];
    if (p.found)
      std::snprintf(text, sizeof text, "%s: %.2f m, %.2f ms", records[i].planner.c_str(),
                    p.length_m, p.time.total);
    else
      std::snprintf(text, sizeof text, "%s: no path", records[i].planner.c_str());
    cv::putText(img, text, {10, y}, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(255, 255, 255), 3,
                cv::LINE_AA);
    cv::putText(img, text, {10, y}, cv::FONT_HERSHEY_SIMPLEX, font,
                kPathColours[std::min<std::size_t>(i, 3)], 1, cv::LINE_AA);
    y += static_cast<int>(24 * font / 0.5);
  }
  write_atomically_via_path(file, [&](const std::filesystem::path& tmp) {
    if (!cv::imwrite(tmp.string(), img))
      throw std::runtime_error("PNG encoder failed for " + file.string());
  });
}

}  // namespace hycar::deliberative
