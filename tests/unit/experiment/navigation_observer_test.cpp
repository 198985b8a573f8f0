// The navigation observer rebuilds the controller's obstacle overlay from the trace's overlay
// lines, which carry only the cells that entered and left it, and draws it on the figure; on a
// video's frames it draws what the controller shows of itself (ABI version 5's drawing).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hycar/controller/hycar_controller.h"
#include "hycar/controller/overlay_trace.h"
#include "hycar/deliberative/obstacle_overlay.h"
#include "hycar/experiment/builtin_hycar.h"
#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/navigation_observer.h"
#include "hycar/experiment/particle_layer.h"
#include "simrob3d/simulation.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/sonar_robot.h"
#include "support/temp_dir.h"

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

// What a run's video frames got from the observers before it, with the readings of each frame's
// cycle; and the cycles on which the host handed the observers the controller's drawing.
struct Filmed {
  struct Frame {
    int cycle = 0;
    mrpt::math::TPose2D truth;
    std::set<std::pair<int, int>> readings;  // (sensor id, beam)
    simrob3d::FrameDrawing drawing;
  };
  std::vector<Frame> frames;
  std::vector<int> drawn_cycles;
};

// Watches a run after the NavigationObserver, so that each frame it is asked to draw on already
// holds what that one drew.
class FrameSpy final : public simrob3d::CycleObserver {
 public:
  explicit FrameSpy(Filmed& filmed) : filmed_(filmed) {}
  std::string csv_header() const override { return ""; }
  void observe(const simrob3d::CycleRecord& c, std::string& /*cells*/) override {
    now_ = {c.cycle, c.truth, {}, {}};
    for (int i = 0; i < c.frame->reading_count; ++i)
      now_.readings.insert({c.frame->readings[i].sensor_id, c.frame->readings[i].beam});
    if (!c.drawing.empty())
      filmed_.drawn_cycles.push_back(c.cycle);
  }
  void add_metrics(std::map<std::string, double>& /*metrics*/) const override {}
  void write_files(const std::filesystem::path& /*dir*/) const override {}
  std::vector<mrpt::math::TPose2D> figure_dots() const override { return {}; }
  std::string figure_label() const override { return ""; }
  void draw_frame(simrob3d::FrameDrawing& frame) const override {
    filmed_.frames.push_back(now_);
    filmed_.frames.back().drawing = frame;
  }

 private:
  Filmed& filmed_;
  Filmed::Frame now_;
};

// The first 60 cycles of the global tour (the robot starts lost, so the particles spread over
// the arena, then gather), a frame every 10, driven by `controller`, as `hycar run` makes the run
// but with the spy after the navigation observer, into the run directory `name`. The scenario
// file has one name for every run, since metrics.json names it.
Filmed film(const hycar::test::TempDir& dir, const std::string& name, const std::string& controller,
            bool video) {
  const std::filesystem::path ini = dir.file("tour.ini");
  std::ofstream(ini)
      << "@include "
      << (hycar::test::kSourceDir / "config/navigation/trinity-tour-global.ini").string() << "\n"
      << "[run]\ncycles = 60\nvideo_period_cycles = 10\n[controller]\n"
      << controller << "\n";
  const auto sc = experiment::ExperimentScenario::load(ini);
  REQUIRE(sc.hycar);
  Filmed filmed;
  simrob3d::RunHooks hooks;
  hooks.observers = [&](const simrob3d::RunContext& run) {
    std::vector<std::unique_ptr<simrob3d::CycleObserver>> observers;
    observers.push_back(std::make_unique<experiment::NavigationObserver>(
        run.telemetry_header, static_cast<int>(sc.hycar->mission.goals.size()),
        experiment::ScoringOptions{}));
    observers.push_back(std::make_unique<FrameSpy>(filmed));
    return observers;
  };
  hooks.write_config = [&sc](std::ostream& out) { sc.write(out); };
  hooks.builtin_controller = [] { return std::make_unique<experiment::BuiltinHycarController>(); };
  hooks.video = video ? simrob3d::VideoMode::TopDown : simrob3d::VideoMode::Off;
  simrob3d::Simulation::run(sc.sim, 1, dir.file(name), nullptr, hooks);
  return filmed;
}

// The particle layer of a frame: the only one in the particles' pink.
const simrob3d::FigureLayer& particles_of(const simrob3d::FrameDrawing& frame) {
  const simrob3d::FigureLayer pink = experiment::particle_layer({});
  std::vector<const simrob3d::FigureLayer*> found;
  for (const auto& l : frame.layers) {
    if (std::equal(l.bgr, l.bgr + 3, pink.bgr))
      found.push_back(&l);
  }
  REQUIRE(found.size() == 1);
  return *found.front();
}

// The same particles, to the millimetre the drawing keeps, and the same readings left out.
void same_drawings(const Filmed& a, const Filmed& b) {
  REQUIRE(a.frames.size() == b.frames.size());
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    INFO("cycle " << a.frames[i].cycle);
    const auto& pa = particles_of(a.frames[i].drawing).cells;
    const auto& pb = particles_of(b.frames[i].drawing).cells;
    REQUIRE(pa.size() == pb.size());
    for (std::size_t k = 0; k < pa.size(); ++k)
      CHECK((pa[k].x == pb[k].x && pa[k].y == pb[k].y));
    CHECK(a.frames[i].drawing.left_out == b.frames[i].drawing.left_out);
  }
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

TEST_CASE("Video frame: the HyCAR controller's particles and the readings its filter left out",
          "[experiment][video]") {
  hycar::test::TempDir dir;
  const Filmed built_in = film(dir, "builtin", "type = hycar", true);
  // The host asks for the drawing on the cycles it draws, and on no other.
  CHECK(built_in.drawn_cycles == std::vector<int>{0, 10, 20, 30, 40, 50});
  REQUIRE(built_in.frames.size() == 6);
  std::size_t left_out = 0;
  for (const auto& f : built_in.frames) {
    INFO("cycle " << f.cycle);
    // Every n-th of KLD's 1000 to 20000 particles: at least 250, fewer than twice that.
    const auto& particles = particles_of(f.drawing).cells;
    CHECK(particles.size() >= 250);
    CHECK(particles.size() < 500);
    // What the filter left out is among the readings of the frame's own cycle.
    for (const auto& r : f.drawing.left_out)
      CHECK(f.readings.count(r) == 1);
    left_out += f.drawing.left_out.size();
    REQUIRE(f.drawing.captions.size() == 3);
    CHECK_THAT(f.drawing.captions[2],
               Catch::Matchers::Contains(std::to_string(f.drawing.left_out.size()) +
                                         " readings left out"));
  }
  // The cart and the box are not on the map: some of their echoes are left out.
  CHECK(left_out > 0);
  // Lost at first, the cloud covers the arena; localized, it gathers round the true pose.
  const auto& first = particles_of(built_in.frames.front().drawing).cells;
  const auto [lo, hi] = std::minmax_element(first.begin(), first.end(),
                                            [](const auto& a, const auto& b) { return a.x < b.x; });
  CHECK(hi->x - lo->x > 1.5);
  const auto& last = built_in.frames.back();
  for (const auto& p : particles_of(last.drawing).cells)
    CHECK(std::hypot(p.x - last.truth.x, p.y - last.truth.y) < 0.15);

  // The plug-in crosses the same ABI, and lock-step modules in one thread publish the same: the
  // same drawings.
  same_drawings(film(dir, "plugin",
                     "type = plugin\nlibrary = " +
                         (hycar::test::kPluginDir / "libhycar_controller.so").string(),
                     true),
                built_in);
  same_drawings(film(dir, "sequential", "type = hycar\n[hycar]\nthreaded = false", true), built_in);
}

TEST_CASE("A HyCAR run without video is asked for no drawing and traces no particles",
          "[experiment][video]") {
  hycar::test::TempDir dir;
  const Filmed filmed = film(dir, "filmed", "type = hycar", true);
  const Filmed plain = film(dir, "plain", "type = hycar", false);
  REQUIRE_FALSE(filmed.drawn_cycles.empty());
  CHECK(plain.drawn_cycles.empty());
  CHECK(plain.frames.empty());
  // The drawing goes to the video only: the records are the same byte for byte, and the trace
  // holds no particle.
  const std::string trace = hycar::test::read_file(dir.file("plain") / "controller_trace.txt");
  REQUIRE_FALSE(trace.empty());
  CHECK(trace.find("particles") == std::string::npos);
  CHECK(hycar::test::read_file(dir.file("filmed") / "controller_trace.txt") == trace);
  for (const char* f : {"cycles.csv", "metrics.json"}) {
    INFO(f);
    CHECK(hycar::test::read_file(dir.file("filmed") / f) ==
          hycar::test::read_file(dir.file("plain") / f));
  }
}
