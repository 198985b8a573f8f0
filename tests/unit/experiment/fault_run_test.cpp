// Faults end to end: the simulator injecting them, the localizer riding along under the
// trajectory driver with the paper's noise (5 % sonar, 10 % encoder, 1 % command), the run's
// fault log and the fault metrics scored against ground truth.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "support/paths.h"
#include "support/read_file.h"
#include "support/run_metrics.h"
#include "support/temp_dir.h"

using namespace hycar;
namespace fs = std::filesystem;

namespace {

// The paper's robot on `waypoints` for `cycles` cycles, tracked by a localizer told its start.
fs::path fault_scenario(const test::TempDir& dir, int cycles, const std::string& waypoints,
                        const std::string& extra) {
  const fs::path path = dir.file("faults.ini");
  std::ofstream(path) << test::paper_robot_in_trinity() << "[run]\ncycles = " << cycles << "\n"
                      << "[controller]\ntype = trajectory\nspeed = 0.1\nwaypoints = " << waypoints
                      << "\n[localizer]\nenabled = true\nparticles = 500\ninit = local\n"
                      << "init_pose = 2.23 1.14 90\n"
                      << extra;
  return path;
}

// cycles.csv as columns by name.
std::map<std::string, std::vector<double>> columns(const fs::path& csv) {
  std::istringstream in(test::read_file(csv));
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream header(line); std::getline(header, cell, ',');)
    names.push_back(cell);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (std::size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i)
      out[names[i]].push_back(std::atof(cell.c_str()));
  }
  return out;
}

const std::string kLoopWaypoints = "2.23 1.60, 2.23 2.23, 1.00 2.23, 1.00 1.13, 2.23 1.13";

}  // namespace

TEST_CASE("a run applies its faults in their windows and logs them", "[experiment][faults]") {
  test::TempDir dir;
  const auto file = fault_scenario(dir, 300, kLoopWaypoints,
                                   "[fault.deaf]\ntype = dead_sonar\nsensor = 12\nstart_s = 5\n"
                                   "duration_s = 20\n"
                                   "[fault.spin]\ntype = spinning\nstart_s = 10\nduration_s = 5\n");
  const auto j = test::run_metrics(file, dir.file("run"), 3);
  CHECK(test::read_file(dir.file("run") / "faults.csv") ==
        "name,type,sensor,start_s,duration_s,onset_cycle,end_cycle,applied_cycles\n"
        "deaf,dead_sonar,12,5,20,50,250,200\n"
        "spin,spinning,,10,5,100,150,50\n");
  REQUIRE(j.at("faults").size() == 2);
  CHECK(j.at("faults")[1].at("onset_cycle") == 100);
  const auto c = columns(dir.file("run") / "cycles.csv");
  // The dead sonar (facing right) reads its 1 m max range through its window; before it, the
  // right hallway's wall some 20 cm away.
  for (int k = 50; k < 250; ++k)
    CHECK(c.at("r12")[k] == 1.0);
  CHECK(c.at("r12")[10] < 0.3);
  // Spinning: the robot stays while the encoders count.
  double odometry = 0;
  for (int k = 101; k < 150; ++k) {
    CHECK(c.at("true_x")[k] == c.at("true_x")[100]);
    CHECK(c.at("true_y")[k] == c.at("true_y")[100]);
    odometry += c.at("odom_dx")[k];
  }
  CHECK(odometry > 0.3);
  const auto& m = j.at("metrics");
  CHECK(m.at("fault_spin_max_error_during_cm").get<double>() > 5);
  CHECK(m.count("fault_deaf_max_error_during_cm") == 1);
}

TEST_CASE("the localizer keeps its pose while the robot is pressed against a wall",
          "[experiment][faults]") {
  // North from the start into the arena's top wall at 2.46 m, reached at cycle 128; the wheels
  // then spin against it for the rest of the run.
  test::TempDir dir;
  const auto file = fault_scenario(dir, 600, "2.23 1.60, 2.23 2.60", "");
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto j = test::run_metrics(file, dir.file("run" + std::to_string(seed)), seed);
    const auto& m = j.at("metrics");
    CHECK(m.at("collisions").get<double>() >= 1);
    CHECK(m.at("odometry_final_error_m").get<double>() > 3);  // 3 m of odometry into the wall
    CHECK(m.at("loc_correct_cycles").get<double>() == 600);
    CHECK(m.at("loc_relocalizations").get<double>() == 0);
  }
}
