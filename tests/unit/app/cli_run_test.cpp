// The programs that run and plan: hycar run, batch, plan, plan-batch and config, as a user
// types them, with their bad input refused in one line.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli_sandbox.h"
#include "support/dir_entries.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/shell.h"
#include "support/write_file.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using hycar::test::count_lines;
using hycar::test::entries_of;
using hycar::test::exe;
using hycar::test::kHycarExecutable;
using hycar::test::kSourceDir;
using hycar::test::report;
using hycar::test::Result;
using hycar::test::Sandbox;
using hycar::test::shell_quote;
using hycar::test::trinity_dxf;
using hycar::test::write_file;

namespace {

std::string scenario_text(const std::string& extra) {
  return hycar::test::paper_robot_in_trinity() +
         "[run]\ncycles = 100\n[controller]\ntype = trajectory\nwaypoints = 2.23 1.60, 2.23 "
         "2.23\n" +
         extra;
}

}  // namespace

TEST_CASE("cli: hycar run records a run and refuses bad scenarios in one line", "[cli]") {
  Sandbox box;
  write_file(box.in("good.ini"), scenario_text(""));
  const Result ok = box.run(exe("hycar") + " run " + shell_quote(box.in("good.ini").string()) +
                            " --seed 4 -o " + shell_quote(box.out("r").string()));
  CHECK(ok.exit_code == 0);
  CHECK(entries_of(box.out("r")) ==
        std::set<std::string>{"config.ini", "cycles.csv", "figure.png", "metrics.json", "seed",
                              "timing.json", "trajectory_odom.tum", "trajectory_true.tum"});
  CHECK(hycar::test::read_file(box.out("r") / "seed") == "4\n");

  struct Bad {
    const char* name;
    std::string text;
    const char* needle;
  };
  const Bad cases[] = {
      {"key.ini", scenario_text("[robot]\nwheelbas = 1\n"), "wheelbase"},
      {"pose.ini", scenario_text("[robot]\nstart_x = 0.5\nstart_y = 1.265\n"), "overlaps"},
      {"sensor.ini", scenario_text("[sonar]\nmin_range = 3\n"), "max_range"},
      {"plugin.ini", scenario_text("[controller]\ntype = plugin\nlibrary = /nonexistent.so\n"),
       "nonexistent.so"}};
  for (const auto& c : cases) {
    INFO(c.name);
    write_file(box.in(c.name), c.text);
    const Result r = box.run(exe("hycar") + " run " + shell_quote(box.in(c.name).string()) +
                             " -o " + shell_quote(box.out(std::string("bad-") + c.name).string()));
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Contains(c.needle));
    CHECK_FALSE(fs::exists(box.out(std::string("bad-") + c.name)));
  }
  const Result missing = box.run(exe("hycar") + " run " + shell_quote(box.in("none.ini").string()));
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Contains("none.ini"));
}

TEST_CASE("cli: hycar batch summarises and skips finished runs", "[cli]") {
  Sandbox box;
  write_file(box.in("good.ini"), scenario_text(""));
  const std::string cmd = exe("hycar") + " batch " + shell_quote(box.in("good.ini").string()) +
                          " --runs 3 --jobs 2 -o " + shell_quote(box.out("b").string());
  const Result first = box.run(cmd);
  CHECK(first.exit_code == 0);
  CHECK_THAT(first.out, Contains("3 runs done"));
  CHECK(fs::exists(box.out("b") / "summary.csv"));
  CHECK(fs::exists(box.out("b") / "run-002" / "metrics.json"));
  const Result again = box.run(cmd);
  CHECK(again.exit_code == 0);
  CHECK_THAT(again.out, Contains("3 already finished"));
}

// hycar plan: the deliberative layer from the command line (issue 10).
namespace {

std::string plan_cmd(const std::string& args) {
  return shell_quote(kHycarExecutable.string()) + " plan " + shell_quote(trinity_dxf().string()) +
         " " + args;
}

}  // namespace

TEST_CASE("cli: hycar plan writes plan.json and plan.png", "[cli][plan]") {
  Sandbox box;
  const auto r = box.run(
      plan_cmd("--from 2.23,1.14 --to 'Room 1' --compare -o " + shell_quote(box.out().string())));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(entries_of(box.out()) == std::set<std::string>{"config.ini", "plan.json", "plan.png"});
  const auto j = nlohmann::json::parse(hycar::test::read_file(box.out("plan.json")));
  CHECK(j["planner"] == "hierarchical");
  CHECK(j["found"] == true);
  CHECK(j["waypoints"].size() >= 2);
  CHECK(j["length_m"].get<double>() > 1.0);
  CHECK(j["min_clearance_m"].get<double>() >= 0.05);
  for (const char* k : {"dijkstra", "astar", "smoothing", "total"})
    CHECK(j["time_ms"].contains(k));
  CHECK(j["region_route"].size() >= 2);
  for (const char* p : {"hierarchical", "astar", "mrpt"})
    CHECK(j["compare"][p]["found"] == true);
}

TEST_CASE("cli: hycar plan exits 3 naming the regions cut off", "[cli][plan]") {
  Sandbox box;
  // Room 3's doorway walled up.
  const auto r = box.run(plan_cmd("--from 2.23,1.14 --to 'Room 3' --block 1.15,0.30,1.35,0.95 -o " +
                                  shell_quote(box.out().string())));
  CHECK(r.exit_code == 3);
  CHECK(count_lines(r.err) == 1);
  CHECK_THAT(r.err, Contains("cut off") && Contains("Room 3"));
  const auto j = nlohmann::json::parse(hycar::test::read_file(box.out("plan.json")));
  CHECK(j["found"] == false);
}

TEST_CASE("cli: hycar plan refuses bad places in one line, writing nothing", "[cli][plan]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--from 5,1 --to 1,1", "outside the map"},
      {"--from 2.23,1.14 --to 0.0,0.0", "inside a wall"},
      {"--from 2.23,1.14 --to 0.045,1.0", "closer than the robot radius"},
      {"--from 2.23,1.14 --to 'Rom 3'", "did you mean 'Room 3'"},
      {"--from 2.23,1.14x --to 1,1", "is not a point"},
      {"--from 2.23,1.14 --to 1,1 --block 1,2,3", "is not a box"},
  };
  for (const auto& [args, message] : cases) {
    Sandbox box;
    const auto r = box.run(plan_cmd(args + " -o " + shell_quote(box.out().string())));
    INFO(args << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Contains(message));
    CHECK(entries_of(box.out()).empty());
  }
  Sandbox box;
  const auto r =
      box.run(plan_cmd("--from 2.23,1.14 --to 0.0,0.0 -o " + shell_quote(box.out().string())));
  CHECK_THAT(r.err, Contains("nearest free point"));
}

TEST_CASE("cli: hycar plan-batch reports every planner on every task", "[cli][plan]") {
  Sandbox box;
  write_file(box.in("tiny.ini"), "[planning]\nmap = " + trinity_dxf().string() +
                                     "\nstart = 2.23 1.14\ngoals = Room 1, 0.12 1.55\n"
                                     "pairs = Room 4 -> Room 3\nrepeat = 2\n");
  const auto r =
      box.run(shell_quote(kHycarExecutable.string()) + " plan-batch " +
              shell_quote(box.in("tiny.ini").string()) + " -o " + shell_quote(box.out().string()));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(entries_of(box.out()) ==
        std::set<std::string>{"REPORT.md", "config.ini", "summary.csv", "summary.json"});
  const auto j = nlohmann::json::parse(hycar::test::read_file(box.out("summary.json")));
  REQUIRE(j["tasks"].size() == 3);
  for (const auto& t : j["tasks"]) {
    CHECK(t["hierarchical"]["found"] == true);
    CHECK(t["length_ratio"].get<double>() <= 1.05);
  }
}

TEST_CASE("cli: hycar plan-batch names a bad task's key", "[cli][plan]") {
  Sandbox box;
  write_file(box.in("bad.ini"), "[planning]\nmap = " + trinity_dxf().string() +
                                    "\nstart = 2.23 1.14\ngoals = Room 1, Room 9\n");
  const auto r =
      box.run(shell_quote(kHycarExecutable.string()) + " plan-batch " +
              shell_quote(box.in("bad.ini").string()) + " -o " + shell_quote(box.out().string()));
  CHECK(r.exit_code == 2);
  CHECK(count_lines(r.err) == 1);
  CHECK_THAT(r.err, Contains("[planning] goals goal 2") && Contains("Room 9"));
  CHECK(entries_of(box.out()).empty());
}

TEST_CASE("cli: hycar config --sequencer-dot draws the sequencer automaton", "[cli]") {
  Sandbox box;
  const Result r = box.run(exe("hycar") + " config --sequencer-dot");
  report(r);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("digraph sequencer {", 0) == 0);
  CHECK(r.out.find("following -> goal_reached") != std::string::npos);
  CHECK(r.out.find("recovering -> planning") != std::string::npos);
  CHECK(r.out.back() == '\n');
}

TEST_CASE("cli: hycar config --config prints a scenario as its run would, and checks every key",
          "[cli]") {
  Sandbox box;
  const fs::path tour = kSourceDir / "config/navigation/trinity-tour.ini";
  const Result r = box.run(exe("hycar") + " config --config " + shell_quote(tour.string()));
  report(r);
  REQUIRE(r.exit_code == 0);
  // The controller's sections, with the values derived from the robot and their formulas.
  CHECK_THAT(r.out, Contains("; derived from the robot, its sensors and the grid: "));
  CHECK_THAT(r.out, Contains("; [vital] stop_safety_distance = 2 (v^2 / 2a + v dt) = "));
  for (const char* section : {"[world]", "[robot]", "[mission]", "[vital]", "[functional]"})
    CHECK_THAT(r.out, Contains(std::string("\n") + section + "\n"));
  // What it prints loads back, giving the same values.
  write_file(box.in("effective.ini"), r.out);
  const Result again =
      box.run(exe("hycar") + " config --config " + shell_quote(box.in("effective.ini").string()));
  REQUIRE(again.exit_code == 0);
  CHECK_THAT(again.out, Contains("\n[vital]\n"));

  write_file(box.in("bad.ini"), "@include " + tour.string() + "\n[vital]\ntarget_sped = 0.1\n");
  const Result bad =
      box.run(exe("hycar") + " config --config " + shell_quote(box.in("bad.ini").string()));
  report(bad);
  CHECK(bad.exit_code == 2);
  CHECK(count_lines(bad.err) == 1);
  CHECK_THAT(bad.err, Contains("[vital] target_sped") && Contains("target_speed"));
  CHECK(bad.out.empty());
}

namespace {

// `hycar run` on the tour with `extra` appended must stop with one line on stderr and exit 2,
// writing nothing; the line is returned.
std::string refused_tour_run(const std::string& extra) {
  Sandbox box;
  const fs::path ini = box.in("bad.ini");
  write_file(ini, "@include " + (kSourceDir / "config/navigation/trinity-tour.ini").string() +
                      "\n" + extra);
  const Result r = box.run(exe("hycar") + " run " + shell_quote(ini.string()) + " -o " +
                           shell_quote(box.out("run").string()));
  report(r);
  CHECK(r.exit_code == 2);
  CHECK(count_lines(r.err) == 1);
  CHECK(entries_of(box.out()).empty());
  return r.err;
}

}  // namespace

TEST_CASE("cli: a mission goal in a wall stops hycar run with one line and exit 2", "[cli]") {
  const std::string err = refused_tour_run("[mission]\ngoals = Room 3, 1.24 0.20\n");
  CHECK_THAT(err, Catch::Contains("[mission] goals"));
  CHECK_THAT(err, Catch::Contains("goal 2"));
}

TEST_CASE("cli: real-time timing on one thread stops hycar run with one line and exit 2", "[cli]") {
  const std::string err = refused_tour_run("[hycar]\ntiming = realtime\nthreaded = false\n");
  CHECK_THAT(err, Catch::Contains("[hycar] threaded"));
  CHECK_THAT(err, Catch::Contains("timing = realtime"));
}

TEST_CASE("cli: inferred layer roles are printed, explained and written into config.ini",
          "[cli][corpus]") {
  Sandbox box;
  const std::string german =
      shell_quote((fs::path(HYCAR_TEST_DATA_DIR) / "plans" / "german.dxf").string());
  const Result r =
      box.run(exe("hycar") + " maps " + german + " -o " + shell_quote(box.out("m").string()));
  report(r);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("layer Wand: walls (name: wand); ") &&
                        Contains("layer T\xC3\xBCr: doors (name: t\xC3\xBCr); 3 ARC, 3 LINE") &&
                        Contains("4 layer roles inferred (Beschriftung: labels, Fenster: walls, "));
  const std::string ini = hycar::test::read_file(box.out("m") / "config.ini");
  CHECK_THAT(ini, Contains("wall_layers = WALL*,A-WALL*,Fenster,Wand\n") &&
                      Contains("door_layers = DOOR*,A-DOOR*,T\xC3\xBCr\n") &&
                      Contains("label_layers = LABEL*,A-ANNO*,TEXT*,A-AREA-IDEN*,Beschriftung\n"));
  // The written config reads the drawing as the inference did, with nothing left to infer.
  const Result again =
      box.run(exe("hycar-dxf2topo") + " " + german + " -o " + shell_quote(box.out("t").string()) +
              " --config " + shell_quote((box.out("m") / "config.ini").string()) + " --explain");
  report(again);
  REQUIRE(again.exit_code == 0);
  CHECK_THAT(again.out, Contains("units: metres ($INSUNITS 6)") &&
                            Contains("  layer Wand: walls (pattern Wand); ") &&
                            Contains("  layer Wand: double lines, 36 segments, 96 % of their "
                                     "length paired within 0.35 m") &&
                            Contains("topology: 3 rooms in 3 regions, 3 door portals"));
  CHECK_THAT(again.out, !Contains("inferred"));
}
