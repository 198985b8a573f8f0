#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "simrob3d/frame_sink.h"

namespace simrob3d {

// What the observers drew of a run every `period` cycles ([run] record_drawing), kept as
// drawing.txt in the run directory: the estimate, particles, plans, overlay cells and captions
// of any controller that publishes its drawing, for hycar view to draw over the finished run as
// the live window drew them. One record per drawn cycle, a line each:
//   cycle N
//   layer B G R CELL_SIZE LABEL
//   line K x y ...      (one per line of the layer)
//   markers K x y ...
//   cells K x y ...
//   caption TEXT
//   left_out K id beam ...
class DrawingLog final : public FrameSink {
 public:
  explicit DrawingLog(int period) : period_(period) {}
  bool draws(int cycle) const override { return cycle % period_ == 0; }
  void add(const CycleRecord& cycle, const World& world, const FrameDrawing& drawing) override;
  void finish_into(const std::filesystem::path& dir) override;

 private:
  int period_;
  std::string text_;
};

// The drawings of a drawing.txt by cycle; empty when there is no such file (a run recorded
// without them). InputError naming the file and line for one that is not a drawing log.
std::map<int, FrameDrawing> read_drawing_log(const std::filesystem::path& file);

}  // namespace simrob3d
