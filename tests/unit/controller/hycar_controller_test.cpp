// The HyCAR controller driving SimRob3D: a short mission in the Trinity arena, run built in and
// as libhycar_controller.so, threaded and not, through the experiments library as `hycar run`
// does. The runs must reach their goal without touching anything, and all four must write the
// same cycles.csv byte for byte.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "hycar/controller/overlay_trace.h"
#include "hycar/core/input_error.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/run_metrics.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

// The paper's robot from its start pose to Room 3 and back out to the middle hallway.
std::string mission(const std::string& controller, bool threaded) {
  return hycar::test::paper_robot_in_trinity() + "[run]\ncycles = 900\n[controller]\n" +
         controller + "\n[mission]\ngoals = Room 3, 1.80 1.13\n[hycar]\nthreaded = " +
         (threaded ? "true" : "false") + "\n";
}

// `text` written into `dir` as NAME.ini and run into the run directory NAME; its metrics.json.
nlohmann::json run_text(const hycar::test::TempDir& dir, const std::string& name,
                        const std::string& text, std::uint64_t seed = 4) {
  const fs::path ini = dir.file(name + ".ini");
  std::ofstream(ini) << text;
  return hycar::test::run_metrics(ini, dir.file(name), seed);
}

}  // namespace

TEST_CASE(
    "HyCAR controller: reaches its goals, the same run built in or as a plug-in, threaded or not",
    "[controller]") {
  hycar::test::TempDir dir;
  const std::string plugin =
      "type = plugin\nlibrary = " + (hycar::test::kPluginDir / "libhycar_controller.so").string();
  const auto built_in = run_text(dir, "builtin", mission("type = hycar", true));
  const auto& m = built_in["metrics"];
  CHECK(m["nav_goals"] == 2);
  CHECK(m["nav_reached"] == 2);
  CHECK(m["collisions"] == 0);
  CHECK(m["loc_error_xy_cm"].get<double>() < 5);
  // The mission over, the controller says so and the run ends before its 900 cycles.
  CHECK(m["nav_finished"] == 1);
  CHECK(m["cycles"].get<double>() < 900);
  run_text(dir, "sequential", mission("type = hycar", false));
  run_text(dir, "plugin", mission(plugin, true));
  const std::string cycles = hycar::test::read_file(dir.file("builtin") / "cycles.csv");
  CHECK(cycles.find(",state,active,command_by,") != std::string::npos);
  CHECK(cycles.find(",following,") != std::string::npos);
  CHECK(hycar::test::read_file(dir.file("sequential") / "cycles.csv") == cycles);
  CHECK(hycar::test::read_file(dir.file("plugin") / "cycles.csv") == cycles);
  CHECK(hycar::test::read_file(dir.file("plugin") / "controller_trace.txt") ==
        hycar::test::read_file(dir.file("builtin") / "controller_trace.txt"));
}

TEST_CASE("HyCAR controller: free-running in real time on a paced run, it drives to its goal",
          "[controller][realtime]") {
  // 12 s of wall time: the simulator paces its cycles, the modules run at their own rates.
  hycar::test::TempDir dir;
  std::string text = mission("type = hycar", true);
  text.replace(text.find("cycles = 900"), 12, "cycles = 120\npace = realtime");
  text.replace(text.find("Room 3, 1.80 1.13"), 17, "2.23 1.60");
  text += "timing = realtime\n";
  const auto m = run_text(dir, "realtime", text)["metrics"];
  CHECK(m["collisions"] == 0);
  CHECK(m["nav_goals"] == 1);
  // The last true pose (TUM: time x y ...) is nearer the goal than the start, 0.46 m from it.
  std::ifstream tum(dir.file("realtime") / "trajectory_true.tum");
  std::string line, last;
  while (std::getline(tum, line))
    last = line.empty() || line[0] == '#' ? last : line;
  std::istringstream in(last);
  double t = 0, x = 0, y = 0;
  REQUIRE(in >> t >> x >> y);
  CHECK(std::hypot(x - 2.23, y - 1.60) < 0.30);
  const std::string cycles = hycar::test::read_file(dir.file("realtime") / "cycles.csv");
  CHECK(cycles.find(",following,") != std::string::npos);
}

TEST_CASE("HyCAR controller: a goal in a wall or an unknown room is refused, naming it",
          "[controller]") {
  hycar::test::TempDir dir;
  std::string text = mission("type = hycar", true);
  text.replace(text.find("Room 3, 1.80 1.13"), 17, "Room 3, Room 9");
  try {
    run_text(dir, "unknown", text);
    FAIL("an unknown room was accepted");
  } catch (const hycar::InputError& e) {
    CHECK(std::string(e.what()).find("goal 2") != std::string::npos);
    CHECK(std::string(e.what()).find("Room 9") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(dir.file("unknown")));
  text = mission("type = hycar", true);
  text.replace(text.find("Room 3, 1.80 1.13"), 17, "1.24 0.20");
  CHECK_THROWS_AS(run_text(dir, "wall", text), hycar::InputError);
  CHECK_FALSE(fs::exists(dir.file("wall") / "metrics.json"));
}

TEST_CASE("HyCAR controller: its sections without it, or an unknown behaviour, are input errors",
          "[controller]") {
  hycar::test::TempDir dir;
  const std::string trajectory = "type = trajectory\nwaypoints = 2.23 1.60, 2.23 2.23";
  CHECK_THROWS_WITH(run_text(dir, "orphan", mission(trajectory, true)),
                    Catch::Contains("[controller] type = hycar"));
  std::string text = mission("type = hycar", true) + "[vital]\npriority = stop, wandr\n";
  CHECK_THROWS_WITH(run_text(dir, "typo", text), Catch::Contains("did you mean 'wander'"));
}

TEST_CASE("HyCAR controller: a box the map lacks enters the overlay and is driven round",
          "[controller]") {
  hycar::test::TempDir dir;
  std::string text = mission("type = hycar", true);
  text.replace(text.find("Room 3, 1.80 1.13"), 17, "Room 3, 2.10 1.13");
  text += "[obstacle.box]\nx = 1.75\ny = 1.13\nlength = 0.10\nwidth = 0.10\n";
  const auto m = run_text(dir, "box", text)["metrics"];
  CHECK(m["collisions"] == 0);
  CHECK(m["nav_goal1_reached"] == 1);
  CHECK(m["nav_replans"].get<double>() >= 1);
  CHECK(m["nav_min_clearance_m"].get<double>() > 0.01);
  // The overlay held the box: cells within a few centimetres of it, at some cycle.
  std::ifstream cycles(dir.file("box") / "cycles.csv");
  std::string line;
  std::getline(cycles, line);
  std::size_t column = 0;
  for (std::size_t pos = 0; pos < line.find(",overlay_cells,"); pos = line.find(',', pos) + 1)
    ++column;
  int most = 0, last = 0;
  while (std::getline(cycles, line)) {
    std::size_t start = 0;
    for (std::size_t c = 0; c < column; ++c)
      start = line.find(',', start) + 1;
    last = std::stoi(line.substr(start));
    most = std::max(most, last);
  }
  CHECK(most > 20);
  // The trace's overlay lines, only what entered and left each time, rebuild it: the count each
  // line states, the count at the end, and the box among the cells held.
  std::ifstream trace(dir.file("box") / "controller_trace.txt");
  hycar::controller::OverlayTraceReader overlay;
  int lines = 0, mismatches = 0;
  while (std::getline(trace, line)) {
    const std::size_t slot = line.find(",overlay,");
    if (slot == std::string::npos)
      continue;
    const std::string content = line.substr(line.find(',', slot + 9) + 1);
    overlay.read(content);
    ++lines;
    if (std::stoul(content) != overlay.cells().size())  // "N cells ..."
      ++mismatches;
  }
  CHECK(lines > 10);
  CHECK(mismatches == 0);
  CHECK(overlay.cells().size() == static_cast<std::size_t>(last));
  CHECK(std::any_of(overlay.ever().begin(), overlay.ever().end(), [&](const auto& c) {
    const auto p = overlay.centre(c);
    return std::hypot(p.x - 1.75, p.y - 1.13) < 0.08;
  }));
}
