#include "hycar/experiment/navigation_observer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hycar/core/atomic_file.h"
#include "hycar/experiment/particle_layer.h"
#include "simrob3d/tum_line.h"

namespace hycar::experiment {

namespace {

constexpr const char* kNeeded[] = {
    "est_x",   "est_y",     "est_theta",    "certainty", "dispersion_xy", "dispersion_theta",
    "grouped", "localized", "relocalizing", "goal",      "goals_reached", "replans",
    "state",   "active",    "command_by",   "target_x",  "target_y"};

std::vector<std::string_view> split(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos)
      return out;
    start = comma + 1;
  }
}

}  // namespace

NavigationObserver::NavigationObserver(const std::string& telemetry_header, int goals,
                                       const ScoringOptions& scoring)
    : goals_(goals),
      score_(scoring),
      goal_time_(static_cast<std::size_t>(goals), -1.0),
      goal_distance_(static_cast<std::size_t>(goals), 0.0),
      goal_reached_(static_cast<std::size_t>(goals), false),
      goal_plan_m_(static_cast<std::size_t>(goals), -1.0) {
  const auto names = split(telemetry_header);
  for (std::size_t i = 0; i < names.size(); ++i)
    columns_[std::string(names[i])] = i;
  for (const char* c : kNeeded) {
    if (!columns_.count(c))
      throw std::logic_error(std::string("navigation scoring: the controller reports no '") + c +
                             "' column");
  }
}

double NavigationObserver::number(std::size_t column) const {
  double v = 0;
  const std::string_view f = column < fields_.size() ? fields_[column] : std::string_view();
  std::from_chars(f.data(), f.data() + f.size(), v);
  return v;
}

std::string NavigationObserver::csv_header() const {
  return ",err_xy,err_theta";
}

void NavigationObserver::read_trace(std::string_view trace) {
  std::istringstream in{std::string(trace)};
  std::string line;
  while (std::getline(in, line)) {
    const auto fields = split(line);
    if (fields.size() < 4)
      continue;
    std::istringstream what{std::string(fields[3])};
    std::string word;
    unsigned long long id = 0;
    if (fields[1] == "plan_request") {
      double sx, sy, gx, gy;
      std::string from, to;
      if (what >> word >> id >> from >> sx >> sy >> to >> gx >> gy) {
        request_goal_[id] = {gx, gy};
        if (goal_points_.empty() || goal_points_.back().x != gx || goal_points_.back().y != gy)
          goal_points_.push_back({gx, gy});
      }
    } else if (fields[1] == "overlay") {
      overlay_.read(fields[3]);
    } else if (fields[1] == "plan" && (what >> word >> id >> word) && word == "found") {
      std::size_t count = 0;
      double length = 0;
      what >> count >> word >> length;
      const std::string content(fields[3]);
      const std::size_t via = content.find(" via");
      std::istringstream pts(via == std::string::npos ? std::string() : content.substr(via + 4));
      std::vector<mrpt::math::TPoint2D> points;
      double x, y;
      char semicolon;
      while (pts >> x >> y >> semicolon)
        points.push_back({x, y});
      const auto goal = request_goal_.find(id);
      if (points.empty() || goal == request_goal_.end())
        continue;
      // The first plan to a goal, or a re-plan: some plan before it went to the same goal.
      const bool first = std::none_of(plans_.begin(), plans_.end(), [&](const auto& p) {
        return p.goal_x == goal->second.x && p.goal_y == goal->second.y;
      });
      plans_.push_back({first, goal->second.x, goal->second.y, std::move(points)});
      if (first && current_goal_ < goals_ &&
          goal_plan_m_[static_cast<std::size_t>(current_goal_)] < 0)
        goal_plan_m_[static_cast<std::size_t>(current_goal_)] = length;
    }
  }
}

std::vector<simrob3d::FigureLayer> NavigationObserver::figure_layers() const {
  simrob3d::FigureLayer first, again, goals;
  for (const auto& p : plans_)
    (p.first ? first : again).lines.push_back(p.points);
  first.bgr[1] = 150;
  first.label = "plans (green)";
  again.bgr[0] = 220;
  again.bgr[1] = 200;
  again.label = "re-plans (cyan)";
  goals.markers = goal_points_;
  goals.bgr[2] = 220;
  goals.label = "goals (red crosses)";
  simrob3d::FigureLayer held, standing;
  for (const auto& c : overlay_.ever())
    (overlay_.cells().count(c) ? standing : held).cells.push_back(overlay_.centre(c));
  held.cell_size = standing.cell_size = overlay_.resolution();
  held.bgr[0] = 170;
  held.bgr[1] = 215;
  held.bgr[2] = 255;
  held.label = "overlay cells (light orange: at some time, brown: at the end)";
  standing.bgr[0] = 0;
  standing.bgr[1] = 80;
  standing.bgr[2] = 170;
  return {held, standing, first, again, goals};
}

void NavigationObserver::draw_frame(simrob3d::FrameDrawing& frame) const {
  simrob3d::FigureLayer standing, earlier, current, goal, estimate;
  for (const auto& c : overlay_.cells())
    standing.cells.push_back(overlay_.centre(c));
  standing.cell_size = overlay_.resolution();
  standing.bgr[1] = 80;
  standing.bgr[2] = 170;
  // The plan answered last, and the plans to its goal before it: the re-plans' history.
  if (!plans_.empty()) {
    const Plan& now = plans_.back();
    for (std::size_t i = 0; i + 1 < plans_.size(); ++i) {
      if (plans_[i].goal_x == now.goal_x && plans_[i].goal_y == now.goal_y)
        earlier.lines.push_back(plans_[i].points);
    }
    current.lines.push_back(now.points);
    goal.markers.push_back({now.goal_x, now.goal_y});
  }
  earlier.bgr[0] = 220;
  earlier.bgr[1] = 200;
  current.bgr[1] = 150;
  current.markers.push_back(target_);
  goal.bgr[2] = 220;
  const auto& e = estimate_.pose;
  std::vector<mrpt::math::TPoint2D> heading{{e.x, e.y}};
  heading.push_back({e.x + 0.1 * std::cos(e.phi), e.y + 0.1 * std::sin(e.phi)});
  estimate.lines.push_back(heading);
  std::vector<mrpt::math::TPoint2D> dispersion;
  constexpr int kSides = 24;
  for (int k = 0; k <= kSides; ++k) {
    const double a = 2 * M_PI * k / kSides;
    dispersion.push_back(
        {e.x + estimate_.dispersion_xy * std::cos(a), e.y + estimate_.dispersion_xy * std::sin(a)});
  }
  estimate.lines.push_back(dispersion);
  estimate.markers.push_back({e.x, e.y});
  estimate.bgr[0] = estimate.bgr[2] = 180;
  frame.layers.push_back(std::move(standing));
  frame.layers.push_back(particle_layer(drawing_.particles));
  for (auto* layer : {&earlier, &current, &goal, &estimate})
    frame.layers.push_back(std::move(*layer));
  frame.left_out.insert(frame.left_out.end(), drawing_.left_out.begin(), drawing_.left_out.end());
  char line[256];
  std::snprintf(line, sizeof line, "sequencer %s, goal %d of %d, %d reached, %g re-plans",
                state_.c_str(), std::min(current_goal_ + 1, goals_), goals_, reached_, replans_);
  frame.captions.push_back(line);
  frame.captions.push_back("behaviours " + active_ + ", command by " + command_by_);
  std::snprintf(line, sizeof line, "estimate: error %.3f m, certainty %.2f, dispersion %.3f m, %s",
                score_.last_error_xy(), estimate_.certainty, estimate_.dispersion_xy,
                localized_ ? "localized" : "not localized");
  std::string estimate_line = line;
  // Only for a controller that draws itself: another one's silence says nothing of its filter.
  if (!drawing_.particles.empty())
    estimate_line += ", " + std::to_string(drawing_.left_out.size()) + " readings left out";
  frame.captions.push_back(estimate_line);
}

void NavigationObserver::observe(const simrob3d::CycleRecord& c, std::string& cells) {
  read_trace(c.trace);
  drawing_ = controller::ControllerDrawing::read(c.drawing);
  fields_ = split(c.telemetry);
  const auto col = [&](const char* name) { return number(columns_.at(name)); };
  localizer::LocalizerState state;
  state.estimate.pose = {col("est_x"), col("est_y"), col("est_theta")};
  state.estimate.certainty = col("certainty");
  state.estimate.dispersion_xy = col("dispersion_xy");
  state.estimate.dispersion_theta = col("dispersion_theta");
  state.estimate.grouped = col("grouped");
  state.localized = col("localized") != 0;
  state.relocalizing = col("relocalizing") != 0;
  score_.add(c.cycle, state, c.truth);
  estimate_ = state.estimate;
  localized_ = state.localized;
  state_ = fields_[columns_.at("state")];
  active_ = fields_[columns_.at("active")];
  command_by_ = fields_[columns_.at("command_by")];
  target_ = {col("target_x"), col("target_y")};
  estimates_.push_back(state.estimate.pose);
  const double time = c.frame->time;
  tum_ += simrob3d::tum_line(time, state.estimate.pose);
  char buf[64];
  std::snprintf(buf, sizeof buf, ",%.6f,%.6f", score_.last_error_xy(), score_.last_error_theta());
  cells += buf;

  // The goals: time and true distance from the moment a goal is taken to the moment it is reached.
  const double step =
      have_last_ ? std::hypot(c.truth.x - last_truth_.x, c.truth.y - last_truth_.y) : 0.0;
  if (current_goal_ < goals_)
    goal_distance_[static_cast<std::size_t>(current_goal_)] += step;
  // The steering of the previous command, over the distance it drove.
  if (have_last_)
    oscillation_.add(last_turn_, step);
  last_turn_ = c.command.turn;
  const int reached = static_cast<int>(col("goals_reached"));
  if (reached > reached_ && current_goal_ < goals_) {
    goal_time_[static_cast<std::size_t>(current_goal_)] = time - goal_started_;
    goal_reached_[static_cast<std::size_t>(current_goal_)] = true;
  }
  reached_ = reached;
  const int goal = static_cast<int>(col("goal"));
  if (goal != current_goal_) {
    current_goal_ = goal;
    goal_started_ = time;
  }
  replans_ = col("replans");
  last_truth_ = c.truth;
  have_last_ = true;
}

void NavigationObserver::add_metrics(std::map<std::string, double>& metrics) const {
  for (const auto& [key, value] : score_.metrics())
    metrics[key] = value;
  metrics["nav_goals"] = goals_;
  metrics["nav_reached"] = reached_;
  metrics["nav_replans"] = replans_;
  metrics["nav_finished"] = current_goal_ >= goals_ ? 1.0 : 0.0;
  // A run succeeds when it reached every goal of its mission.
  metrics["nav_success"] = goals_ > 0 && reached_ >= goals_ ? 1.0 : 0.0;
  // Distance driven over the first plans' length, for the goals reached: 1 is the planner's
  // shortest way driven exactly.
  double driven = 0, planned = 0;
  metrics["nav_oscillation"] = oscillation_.per_metre();
  if (const auto it = metrics.find("min_clearance_m"); it != metrics.end())
    metrics["nav_min_clearance_m"] = it->second;
  for (int g = 0; g < goals_; ++g) {
    const std::string k = "nav_goal" + std::to_string(g + 1);
    const auto i = static_cast<std::size_t>(g);
    metrics[k + "_reached"] = goal_reached_[i] ? 1.0 : 0.0;
    if (goal_reached_[i]) {
      metrics[k + "_time_s"] = goal_time_[i];
      metrics[k + "_path_m"] = goal_distance_[i];
    }
    if (goal_plan_m_[i] >= 0)
      metrics[k + "_plan_m"] = goal_plan_m_[i];
    if (goal_reached_[i] && goal_plan_m_[i] > 0) {
      driven += goal_distance_[i];
      planned += goal_plan_m_[i];
    }
  }
  if (planned > 0)
    metrics["nav_path_ratio"] = driven / planned;
  double time = 0;
  int timed = 0;
  for (int g = 0; g < goals_; ++g) {
    if (goal_reached_[static_cast<std::size_t>(g)]) {
      time += goal_time_[static_cast<std::size_t>(g)];
      ++timed;
    }
  }
  if (timed > 0)
    metrics["nav_goal_time_s"] = time / timed;
}

void NavigationObserver::write_files(const std::filesystem::path& dir) const {
  write_atomically(dir / "trajectory_est.tum", [&](std::ostream& o) { o << tum_; });
}

}  // namespace hycar::experiment
