#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "simrob3d/controller_api.h"

namespace simrob3d {

// One cycle as the host ran it, for whatever watches the run.
struct CycleRecord {
  int cycle = 0;
  mrpt::math::TPose2D truth;               // where the robot was when its sensors read
  const SR3_SensorFrame* frame = nullptr;  // what the controller got; valid during the call
  SR3_Command command{};                   // what it answered
  // What the controller reported of itself this cycle (ABI version 3), comma-separated in the
  // order of its telemetry header; empty when it reports nothing. Valid during the call.
  std::string_view telemetry;
  std::string_view trace;  // the controller's trace lines of this cycle, likewise
  // What the controller would show of itself in a picture of this cycle (ABI version 5): only on
  // the cycles the run's video draws, empty on every other. Valid during the call.
  std::string_view drawing;
};

// Something an observer adds to the run's figure: lines, markers and filled squares in world
// coordinates.
struct FigureLayer {
  std::vector<std::vector<mrpt::math::TPoint2D>> lines;
  std::vector<mrpt::math::TPoint2D> markers;
  // Squares of side cell_size (m) centred on these points, filled, drawn under every line.
  std::vector<mrpt::math::TPoint2D> cells;
  double cell_size = 0;
  unsigned char bgr[3] = {0, 0, 0};
  std::string label;  // for the legend
};

// What an observer adds to one frame of the run's video ([run] video), as of the cycle it last
// observed: layers drawn over the world as it stands then, lines for the frame's caption, and
// which of that cycle's readings its localizer's distance filter left out.
struct FrameDrawing {
  std::vector<FigureLayer> layers;
  std::vector<std::string> captions;
  std::vector<std::pair<int, int>> left_out;  // (sensor id, beam)

  bool leaves_out(int sensor_id, int beam) const {
    return std::find(left_out.begin(), left_out.end(), std::pair{sensor_id, beam}) !=
           left_out.end();
  }
};

// Something that watches a run without steering it, such as a localizer scored against ground
// truth in the Table 1 runs. It sees every cycle once the controller has answered and adds to
// the run's record: columns of cycles.csv, metrics, files and dots on the figure.
class CycleObserver {
 public:
  virtual ~CycleObserver() = default;
  // Its cycles.csv columns, each with its leading comma.
  virtual std::string csv_header() const = 0;
  // Appends this cycle's cells (each with its leading comma) to `cells`.
  virtual void observe(const CycleRecord& cycle, std::string& cells) = 0;
  virtual void add_metrics(std::map<std::string, double>& metrics) const = 0;
  // Writes its own files into the run's staging directory.
  virtual void write_files(const std::filesystem::path& dir) const = 0;
  // Poses the figure shows as dots, and the legend's name for them.
  virtual std::vector<mrpt::math::TPose2D> figure_dots() const = 0;
  virtual std::string figure_label() const = 0;
  // Further layers drawn under the dots: plans, goals, map cells.
  virtual std::vector<FigureLayer> figure_layers() const { return {}; }
  // Adds to the video frame of the cycle just observed; asked only when the run has a video.
  virtual void draw_frame(FrameDrawing& /*frame*/) const {}
};

}  // namespace simrob3d
