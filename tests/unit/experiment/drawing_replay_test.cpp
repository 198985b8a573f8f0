#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "hycar/core/input_error.h"
#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"
#include "simrob3d/run_replay.h"
#include "support/paths.h"
#include "support/temp_dir.h"
#include "support/write_file.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The HyCAR controller on its way to Room 3 for 60 cycles, with or without its drawing.
fs::path tour(const hycar::test::TempDir& dir, bool record) {
  const fs::path path = dir.file(record ? "drawn.ini" : "plain.ini");
  hycar::test::write_file(path, hycar::test::paper_robot_in_trinity() +
                                    "[controller]\ntype = hycar\n[mission]\ngoals = Room 3\n"
                                    "init = known\n[run]\ncycles = 60\nvideo_period_cycles = 10\n"
                                    "record_drawing = " +
                                    (record ? "true" : "false") + "\n");
  return path;
}

}  // namespace

TEST_CASE("a run recorded with its drawing gives hycar view the controller's estimate and plan",
          "[experiment][replay]") {
  const hycar::test::TempDir dir;
  for (const bool record : {false, true}) {
    hycar::experiment::run_scenario(
        hycar::experiment::ExperimentScenario::load(tour(dir, record).string()), 3,
        dir.file(record ? "drawn" : "plain"));
  }
  // Asking the controller for its drawing changes nothing it does.
  CHECK(file_text(dir.file("drawn/cycles.csv")) == file_text(dir.file("plain/cycles.csv")));
  CHECK_FALSE(fs::exists(dir.file("plain/drawing.txt")));
  REQUIRE(fs::exists(dir.file("drawn/drawing.txt")));

  const auto sc =
      hycar::experiment::ExperimentScenario::load(dir.file("drawn/config.ini").string()).sim;
  const simrob3d::RunReplay drawn(sc, dir.file("drawn"));
  const simrob3d::RunReplay plain(sc, dir.file("plain"));
  CHECK(plain.drawing(30).layers.empty());
  const simrob3d::FrameDrawing& at30 = drawn.drawing(30);
  REQUIRE_FALSE(at30.layers.empty());
  CHECK_FALSE(at30.captions.empty());
  bool plan = false, estimate = false;
  for (const auto& layer : at30.layers) {
    plan = plan || (!layer.lines.empty() && layer.lines.front().size() >= 2);
    estimate = estimate || !layer.markers.empty();
  }
  CHECK(plan);
  CHECK(estimate);
  // Between two drawn cycles, the last one drawn stands.
  const simrob3d::FrameDrawing& at35 = drawn.drawing(35);
  REQUIRE(at35.layers.size() == at30.layers.size());
  CHECK(at35.layers.front().markers == at30.layers.front().markers);
  CHECK(at35.captions == at30.captions);

  // A drawing log that is not one is named by file and line.
  std::string text = file_text(dir.file("drawn/drawing.txt"));
  text.insert(text.find('\n') + 1, "layer 1 2\n");
  hycar::test::write_file(dir.file("drawn/drawing.txt"), text);
  CHECK_THROWS_WITH(simrob3d::RunReplay(sc, dir.file("drawn")),
                    Contains("drawing.txt:2") && Contains("a colour and a cell size"));
}
