#include "run_recorder.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "fault_log.h"
#include "figure_canvas.h"
#include "hycar/core/atomic_file.h"
#include "hycar/core/staged_outputs.h"
#include "hycar/maps/environment.h"
#include "simrob3d/frame_sink.h"
#include "simrob3d/scenario.h"
#include "simrob3d/tum_line.h"
#include "simrob3d/world.h"

namespace simrob3d {
namespace fs = std::filesystem;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace {

TPose2D compose(const TPose2D& p, const Motion& m) {
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  return {p.x + c * m.dx - s * m.dy, p.y + s * m.dx + c * m.dy,
          std::remainder(p.phi + m.dtheta, 2 * M_PI)};
}

// The legend in a white band above the figure, wrapped to its width.
void draw_legend(cv::Mat& img, const std::vector<std::string>& entries) {
  constexpr double kFont = 0.45;
  constexpr int kLine = 18, kMargin = 8;
  std::vector<std::string> lines{""};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string entry = entries[i] + (i + 1 < entries.size() ? "," : "");
    const std::string longer = lines.back().empty() ? entry : lines.back() + " " + entry;
    int baseline = 0;
    const int width = cv::getTextSize(longer, cv::FONT_HERSHEY_SIMPLEX, kFont, 1, &baseline).width;
    if (lines.back().empty() || width <= img.cols - 2 * kMargin)
      lines.back() = longer;
    else
      lines.push_back(entry);
  }
  const int band = static_cast<int>(lines.size()) * kLine + kMargin;
  cv::copyMakeBorder(img, img, band, 0, 0, 0, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    cv::putText(img, lines[i], cv::Point(kMargin, kLine * static_cast<int>(i + 1)),
                cv::FONT_HERSHEY_SIMPLEX, kFont, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
}

void draw_figure(const fs::path& path, const hycar::maps::Environment& env, const World& world,
                 const std::vector<TPose2D>& truth, const std::vector<TPose2D>& odom,
                 const std::vector<CycleObserver*>& observers,
                 const std::vector<std::vector<TPoint2D>>& obstacle_paths) {
  const FigureCanvas canvas(env.grid);
  cv::Mat img = canvas.background().clone();
  std::vector<FigureLayer> layers;
  for (const CycleObserver* o : observers) {
    for (FigureLayer& layer : o->figure_layers())
      layers.push_back(std::move(layer));
  }
  // The layers' cells first, so that every line stays visible over them.
  canvas.draw_cells(img, layers);
  canvas.draw_walls(img, world);
  for (const auto& path : obstacle_paths) {
    canvas.draw_polyline(img, path, false, cv::Scalar(0, 140, 255), 1);
    if (!path.empty())
      cv::circle(img, canvas.px(path.back()), 4, cv::Scalar(0, 140, 255), cv::FILLED);
  }
  auto path_of = [&](const std::vector<TPose2D>& poses, const cv::Scalar& colour) {
    std::vector<TPoint2D> points;
    for (const auto& p : poses)
      points.push_back({p.x, p.y});
    canvas.draw_polyline(img, points, false, colour, 2);
  };
  path_of(odom, cv::Scalar(0, 180, 240));
  path_of(truth, cv::Scalar(200, 80, 0));
  std::vector<std::string> legend{"true path (blue)", "odometry (yellow)"};
  canvas.draw_lines(img, layers);
  for (const FigureLayer& layer : layers) {
    if (!layer.label.empty())
      legend.push_back(layer.label);
  }
  // Dots rather than a line: during global localization the estimate jumps between hypotheses.
  for (const CycleObserver* o : observers) {
    const auto poses = o->figure_dots();
    for (const auto& p : poses)
      cv::circle(img, canvas.px({p.x, p.y}), 1, cv::Scalar(180, 0, 180), cv::FILLED, cv::LINE_AA);
    if (!poses.empty())
      legend.push_back(o->figure_label());
  }
  if (!truth.empty())
    cv::circle(img, canvas.px({truth.front().x, truth.front().y}), 5, cv::Scalar(0, 160, 0),
               cv::FILLED);
  for (const auto& c : world.collisions())
    cv::drawMarker(img, canvas.px(c.where), cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS, 12, 2);
  legend.push_back("world walls (red)");
  legend.push_back("obstacles (orange)");
  draw_legend(img, legend);
  hycar::write_atomically_via_path(path, [&](const fs::path& tmp) {
    if (!cv::imwrite(tmp.string(), img))
      throw std::runtime_error("PNG encoder failed");
  });
}

}  // namespace

RunRecorder::RunRecorder(const std::vector<RangeSensorSpec>& sensors,
                         const std::vector<CycleObserver*>& observers, const World& world,
                         std::size_t obstacles, const std::string& telemetry_header)
    : sensors_(sensors),
      observers_(observers),
      truth_{world.robot_pose()},
      odom_path_{world.robot_pose()},
      obstacle_paths_(obstacles) {
  csv_ =
      "cycle,time,true_x,true_y,true_theta,odom_dx,odom_dy,odom_dtheta,cmd_speed,cmd_turn,"
      "collisions";
  telemetry_ = !telemetry_header.empty();
  if (telemetry_)
    csv_ += "," + telemetry_header;
  for (const CycleObserver* o : observers_)
    csv_ += o->csv_header();
  for (const auto& s : sensors_) {
    for (int b = 0; b < s.info().beams; ++b) {
      csv_ += ",r";
      csv_ += std::to_string(s.id);
      if (s.kind == SR3_LASER) {
        csv_ += '_';
        csv_ += std::to_string(b);
      }
    }
  }
  csv_ += "\n";
}

void RunRecorder::record(const CycleRecord& c, const std::string& observer_cells,
                         const std::vector<SR3_Reading>& readings, const Motion& odom,
                         const World& world, const std::string& trace) {
  const SR3_SensorFrame& frame = *c.frame;
  const TPose2D now = world.robot_pose();
  distance_ += std::hypot(now.x - c.truth.x, now.y - c.truth.y);
  truth_.push_back(now);
  odom_path_.push_back(compose(odom_path_.back(), odom));
  for (std::size_t i = 0; i < obstacle_paths_.size(); ++i)
    obstacle_paths_[i].push_back(world.obstacle_position(i));
  char buf[128];
  std::snprintf(buf, sizeof buf, "%d,%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%zu", c.cycle,
                frame.time, c.truth.x, c.truth.y, c.truth.phi, frame.odom_dx, frame.odom_dy,
                frame.odom_dtheta, c.command.speed, c.command.turn, world.collisions().size());
  csv_ += buf;
  if (telemetry_) {
    csv_ += ',';
    csv_ += c.telemetry;
  }
  csv_ += observer_cells;
  trace_ += trace;
  // One column per beam of every sensor; empty where the sensor did not read this cycle.
  std::size_t next = 0;
  for (const auto& s : sensors_) {
    const bool read = next < readings.size() && readings[next].sensor_id == s.id;
    for (int b = 0; b < s.info().beams; ++b) {
      if (read) {
        std::snprintf(buf, sizeof buf, ",%.5f", readings[next++].range);
        csv_ += buf;
      } else {
        csv_ += ",";
      }
    }
  }
  csv_ += "\n";
  tum_true_ += tum_line(frame.time, c.truth);
  tum_odom_ += tum_line(frame.time, odom_path_[odom_path_.size() - 2]);
}

void RunRecorder::write(const fs::path& run_dir, const Scenario& sc, std::uint64_t seed,
                        const std::string& controller, const std::map<std::string, double>& m,
                        double wall_s, const hycar::maps::Environment& env, const World& world,
                        const std::string& config, const std::vector<FrameSink*>& sinks) const {
  nlohmann::json j;
  j["scenario"] = sc.file;
  j["seed"] = seed;
  j["controller"] = controller;
  j["metrics"] = m;
  nlohmann::json collisions = nlohmann::json::array();
  for (const auto& c : world.collisions()) {
    collisions.push_back({{"time", c.time},
                          {"x", c.where.x},
                          {"y", c.where.y},
                          {"with", c.with},
                          {"robot_closing_mps", c.robot_closing},
                          {"other_closing_mps", c.other_closing},
                          {"caused_by", to_string(c.cause)}});
  }
  j["collision_log"] = collisions;
  const int cycles_run = static_cast<int>(m.at("cycles"));
  // Only a run with faults has a fault log, so that every other run's record stays as it was.
  if (!sc.faults.empty())
    j["faults"] = fault_log_json(sc.faults, cycles_run);
  // Timing is kept apart from the metrics so that metrics.json stays identical across runs.
  std::ostringstream timing;
  timing << "{\"wall_time_s\": " << wall_s << ", \"cycles_per_second\": " << m.at("cycles") / wall_s
         << "}\n";

  hycar::ensure_writable_directory(run_dir);
  hycar::write_all_or_nothing(run_dir, [&](const fs::path& dir) {
    hycar::write_atomically(dir / "config.ini", [&](std::ostream& o) { o << config; });
    hycar::write_atomically(dir / "seed", [&](std::ostream& o) { o << seed << "\n"; });
    hycar::write_atomically(dir / "cycles.csv", [&](std::ostream& o) { o << csv_; });
    hycar::write_atomically(dir / "trajectory_true.tum", [&](std::ostream& o) { o << tum_true_; });
    hycar::write_atomically(dir / "trajectory_odom.tum", [&](std::ostream& o) { o << tum_odom_; });
    if (telemetry_)
      hycar::write_atomically(dir / "controller_trace.txt", [&](std::ostream& o) { o << trace_; });
    if (!sc.faults.empty()) {
      hycar::write_atomically(dir / "faults.csv",
                              [&](std::ostream& o) { o << fault_log_csv(sc.faults, cycles_run); });
    }
    for (const CycleObserver* o : observers_)
      o->write_files(dir);
    hycar::write_atomically(dir / "timing.json", [&](std::ostream& o) { o << timing.str(); });
    draw_figure(dir / "figure.png", env, world, truth_, odom_path_, observers_, obstacle_paths_);
    for (FrameSink* sink : sinks) {
      if (sink)
        sink->finish_into(dir);
    }
    // Last, so that a run directory with metrics.json is a finished run.
    hycar::write_atomically(dir / "metrics.json", [&](std::ostream& o) { o << j.dump(1) << "\n"; });
  });
}

}  // namespace simrob3d
