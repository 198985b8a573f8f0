#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hycar/controller/controller_drawing.h"
#include "hycar/controller/overlay_trace.h"
#include "hycar/experiment/localization_score.h"
#include "hycar/vital/steering_oscillation.h"
#include "simrob3d/cycle_observer.h"

namespace hycar::experiment {

// Scores a navigation run from outside the controller: the controller's telemetry (its estimate,
// its sequencer's goal count) against ground truth. It gives metrics.json the nav_* figures
// (goals reached, time and distance per goal, re-plans) and the localizer's loc_* figures over
// the navigation, as in the paper's §4.
class NavigationObserver final : public simrob3d::CycleObserver {
 public:
  // `telemetry_header` is the controller's columns. A controller that lacks one this reads is
  // not the HyCAR controller: std::logic_error naming the column.
  NavigationObserver(const std::string& telemetry_header, int goals, const ScoringOptions& scoring);

  std::string csv_header() const override;
  void observe(const simrob3d::CycleRecord& cycle, std::string& cells) override;
  void add_metrics(std::map<std::string, double>& metrics) const override;
  void write_files(const std::filesystem::path& dir) const override;
  std::vector<mrpt::math::TPose2D> figure_dots() const override { return estimates_; }
  std::string figure_label() const override { return "estimate (magenta)"; }
  // From the controller's trace: the goals, each goal's first plan and its re-plans, the cells
  // the obstacle overlay held at some cycle and those it holds at the end.
  std::vector<simrob3d::FigureLayer> figure_layers() const override;
  // The video frame's: the overlay's cells now, the plans to the current goal, the estimate with
  // its dispersion, the controller's drawing (ABI version 5: a subsample of its particles, and
  // the readings its distance filter left out, which the video marks), and the sequencer's state
  // as text. A controller that does not draw itself leaves the particles and marks out.
  void draw_frame(simrob3d::FrameDrawing& frame) const override;

 private:
  double number(std::size_t column) const;
  void read_trace(std::string_view trace);

  std::map<std::string, std::size_t> columns_;
  std::vector<std::string_view> fields_;  // this cycle's telemetry, split
  int goals_ = 0;
  LocalizationScore score_;
  std::vector<mrpt::math::TPose2D> estimates_;
  std::string tum_;
  // Per goal: when it ended (s, -1 while not reached), and the true distance driven for it.
  std::vector<double> goal_time_;
  std::vector<double> goal_distance_;
  std::vector<bool> goal_reached_;
  // Per goal: the length of its first plan (m, -1 while none), the shortest way the planner knew
  // from where the goal was taken, against which the distance driven is measured.
  std::vector<double> goal_plan_m_;
  int current_goal_ = 0;
  int reached_ = 0;
  double goal_started_ = 0;
  double replans_ = 0;
  bool have_last_ = false;
  mrpt::math::TPose2D last_truth_;
  // The last cycle's sequencer and localizer, for the video's caption.
  std::string state_, active_, command_by_;
  mrpt::math::TPoint2D target_;
  localizer::PoseEstimate estimate_;
  bool localized_ = false;
  controller::ControllerDrawing drawing_;  // the last cycle's, empty but on the video's frames
  double last_turn_ = 0;
  // From the trace: each plan request's goal, and the plans in order with whether each is the
  // first for its goal.
  std::map<std::uint64_t, mrpt::math::TPoint2D> request_goal_;
  std::vector<mrpt::math::TPoint2D> goal_points_;
  struct Plan {
    bool first;
    double goal_x, goal_y;
    std::vector<mrpt::math::TPoint2D> points;
  };
  std::vector<Plan> plans_;
  controller::OverlayTraceReader overlay_;
  vital::SteeringOscillation oscillation_{vital::SteeringOscillation::Options{}};
};

}  // namespace hycar::experiment
