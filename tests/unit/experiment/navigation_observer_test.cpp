// The navigation observer rebuilds the controller's obstacle overlay from the trace's overlay
// lines, which carry only the cells that entered and left it, and draws it on the figure.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "hycar/controller/hycar_controller.h"
#include "hycar/controller/overlay_trace.h"
#include "hycar/deliberative/obstacle_overlay.h"
#include "hycar/experiment/navigation_observer.h"
#include "support/sonar_robot.h"

using namespace hycar;
using controller::OverlayTraceReader;
using deliberative::ObstacleOverlay;
using Cells = std::set<OverlayTraceReader::Cell>;

namespace {

Cells cells_of(const ObstacleOverlay& overlay) {
  Cells out;
  for (int cy = 0; cy < overlay.height(); ++cy) {
    for (int cx = 0; cx < overlay.width(); ++cx) {
      if (overlay.is_obstacle(static_cast<std::size_t>(cy) * overlay.width() + cx))
        out.insert({cx, cy});
    }
  }
  return out;
}

// The controller's side of the overlay's trace, and a NavigationObserver reading the trace cycle
// by cycle (with telemetry of zeros).
class Trace {
 public:
  explicit Trace(const ObstacleOverlay& overlay)
      : overlay_(overlay), observer_(controller::HycarController::telemetry_header(), 1, {}) {
    for (const char c : controller::HycarController::telemetry_header()) {
      if (c == ',')
        telemetry_ += ",0";
    }
    telemetry_ = "0" + telemetry_;
  }

  // One cycle in which the overlay has a new version: the trace line's content.
  std::string publish() {
    const std::string content = controller::overlay_trace(traced_.get(), overlay_);
    traced_ = std::make_shared<const ObstacleOverlay>(overlay_);
    ++cycle_;
    const std::string line =
        std::to_string(cycle_) + ",overlay," + std::to_string(cycle_) + "," + content + "\n";
    SR3_SensorFrame frame{};
    frame.time = 0.1 * cycle_;
    simrob3d::CycleRecord record;
    record.cycle = cycle_;
    record.frame = &frame;
    record.telemetry = telemetry_;
    record.trace = line;
    std::string cells;
    observer_.observe(record, cells);
    reader_.read(content);
    return content;
  }
  const OverlayTraceReader& reader() const { return reader_; }
  const experiment::NavigationObserver& observer() const { return observer_; }

 private:
  const ObstacleOverlay& overlay_;
  std::shared_ptr<const ObstacleOverlay> traced_;
  int cycle_ = 0;
  OverlayTraceReader reader_;
  experiment::NavigationObserver observer_;
  std::string telemetry_;
};

long pairs(const std::string& content) {
  return std::count(content.begin(), content.end(), ';');
}

}  // namespace

TEST_CASE("Overlay trace: lines carry what entered and left, and rebuild the overlay's cells",
          "[experiment]") {
  const maps::GridMap grid = test::grid_of(test::l_room(), 0.02, 0.04);
  ObstacleOverlay overlay(grid);
  Trace trace(overlay);
  // The first line gives the grid's geometry; nothing is in the overlay yet.
  const std::string first = trace.publish();
  CHECK(first.rfind("0 cells grid 0.020000 ", 0) == 0);
  CHECK(pairs(first) == 0);

  Cells ever;
  // After each change: the cells rebuilt so far are the overlay's, and the line starts with their
  // count.
  const auto changed = [&] {
    const std::string content = trace.publish();
    const Cells now = cells_of(overlay);
    ever.insert(now.begin(), now.end());
    CHECK(trace.reader().cells() == now);
    CHECK(trace.reader().ever() == ever);
    CHECK(content.rfind(std::to_string(now.size()) + " cells", 0) == 0);
    CHECK(content.find(" grid ") == std::string::npos);
    return content;
  };
  // Boxes of n x n cells from cell (cx, cy).
  const auto box_of = [&](int cx, int cy, int n) {
    const double margin = grid.resolution() / 4;
    const auto lo = grid.cell_center(cx, cy), hi = grid.cell_center(cx + n - 1, cy + n - 1);
    overlay.add_box({lo.x - margin, lo.y - margin}, {hi.x + margin, hi.y + margin});
  };
  const int bx = grid.cell_x(0.50), by = grid.cell_y(0.20);
  box_of(bx, by, 5);
  const std::string box = changed();
  CHECK(pairs(box) == 25);
  CHECK(box.find(" out ") == std::string::npos);

  overlay.add_disc({1.20, 0.25}, 0.05);
  const std::size_t disc = cells_of(overlay).size() - 25;
  CHECK(pairs(changed()) == static_cast<long>(disc));  // the box is not listed again

  overlay.remove_cell(bx, by);
  overlay.remove_cell(bx + 1, by);
  const std::string removed = changed();
  CHECK(removed.find(" in ") == std::string::npos);
  CHECK(pairs(removed) == 2);

  // Everything out and a box elsewhere, in one version.
  overlay.clear();
  box_of(grid.cell_x(0.10), grid.cell_y(0.10), 3);
  CHECK(pairs(changed()) == static_cast<long>(25 - 2 + disc + 9));
  REQUIRE(trace.reader().cells().size() == 9);

  // The figure: the cells held at the end, and those held only before, in world coordinates.
  const auto layers = trace.observer().figure_layers();
  std::vector<const simrob3d::FigureLayer*> with_cells;
  for (const auto& l : layers) {
    if (!l.cells.empty())
      with_cells.push_back(&l);
  }
  REQUIRE(with_cells.size() == 2);
  std::size_t held = 0, standing = 0;
  for (const auto* l : with_cells) {
    CHECK(l->cell_size == Approx(0.02));
    for (const auto& p : l->cells) {
      const OverlayTraceReader::Cell c{grid.cell_x(p.x), grid.cell_y(p.y)};
      const auto centre = grid.cell_center(c.first, c.second);
      CHECK(std::hypot(centre.x - p.x, centre.y - p.y) < 1e-6);
      CHECK(ever.count(c) == 1);
      (overlay.is_obstacle(grid.index(c.first, c.second)) ? standing : held)++;
    }
  }
  CHECK(standing == 9);
  CHECK(held == ever.size() - 9);
  CHECK(std::any_of(layers.begin(), layers.end(), [](const auto& l) {
    return !l.cells.empty() && l.label.find("overlay") != std::string::npos;
  }));
}

TEST_CASE("Video frame: the overlay's cells as they stand, and the sequencer as text",
          "[experiment][video]") {
  const maps::GridMap grid = test::grid_of(test::l_room(), 0.02, 0.04);
  ObstacleOverlay overlay(grid);
  Trace trace(overlay);
  trace.publish();
  overlay.add_disc({1.20, 0.25}, 0.05);
  trace.publish();
  overlay.clear();
  overlay.add_disc({0.50, 0.20}, 0.03);
  trace.publish();
  simrob3d::FrameDrawing frame;
  trace.observer().draw_frame(frame);
  // The second disc only: a frame shows the overlay of its cycle, not every cell it ever held.
  Cells drawn;
  for (const auto& l : frame.layers) {
    for (const auto& p : l.cells)
      drawn.insert({grid.cell_x(p.x), grid.cell_y(p.y)});
  }
  CHECK(drawn == cells_of(overlay));
  REQUIRE(frame.captions.size() == 3);
  CHECK_THAT(frame.captions[0], Catch::Matchers::Contains("sequencer 0, goal 1 of 1"));
  CHECK(frame.left_out.empty());
}
