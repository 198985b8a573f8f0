// Speed of the HyCAR controller (issue 11). Target: on one core, in lock-step, the whole
// controller (localizer and the three layers, planning included) averages at most 1 ms a cycle
// over config/navigation/trinity-tour.ini. The mission is run once in SimRob3D; its cycles.csv
// holds every frame the controller was given (odometry and each sonar reading), which are then
// replayed into a fresh controller with the run's seed, so that only the controller is timed.
// The per-module shares come from the scheduler's own clock.
//
// The anchor, timed in the same run over the same frames, is MRPT's pf-localization filter
// (CMonteCarloLocalization2D, 1000 particles, MRPT's Gaussian odometry model, systematic
// resampling) scoring the frame's 16 sonar ranges as a 16-beam 360-degree scan against the
// likelihood field of the same map: MRPT's occupancy grid has no sonar likelihood, and a scan
// of as many beams is what pf-localization itself would be given. It is one localizer update
// alone, without any control layer; the ratio says what the whole controller costs against it
// on whatever machine runs the benchmark.
#include <catch2/catch.hpp>

#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/slam/CMonteCarloLocalization2D.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/abi/abi_frame.h"
#include "hycar/config/config_file.h"
#include "hycar/controller/hycar_controller.h"
#include "hycar/core/module_seed.h"
#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/scenario_run.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/grid_map.h"
#include "simrob3d/robot_info.h"

namespace fs = std::filesystem;
using namespace hycar;

namespace {

const fs::path kScenario = fs::path(HYCAR_SOURCE_DIR) / "config/navigation/trinity-tour.ini";
constexpr std::uint64_t kSeed = 1;
// The simulator hands its controller module_seed(seed, 4) (simulation.cpp's kController).
constexpr std::uint64_t kControllerStream = 4;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ','))
    out.push_back(cell);
  return out;
}

// The frames of a run, read back from its cycles.csv: odometry, then r<sensor> per sonar.
std::vector<SensorFrame> frames_of(const fs::path& cycles) {
  std::ifstream in(cycles);
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  std::size_t time = 0, odom = 0;
  std::vector<std::pair<std::size_t, int>> sonars;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "time")
      time = i;
    if (header[i] == "odom_dx")
      odom = i;
    if (header[i].size() > 1 && header[i][0] == 'r' && std::isdigit(header[i][1]))
      sonars.emplace_back(i, std::atoi(header[i].c_str() + 1));
  }
  std::vector<SensorFrame> frames;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    SensorFrame f;
    f.cycle = frames.size();
    f.time = std::stod(cells[time]);
    f.odometry = {std::stod(cells[odom]), std::stod(cells[odom + 1]), std::stod(cells[odom + 2])};
    for (const auto& [column, sensor] : sonars) {
      if (column < cells.size() && !cells[column].empty())
        f.readings.push_back({sensor, 0, std::stod(cells[column])});
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

RobotModel robot_of(const experiment::ExperimentScenario& sc) {
  std::vector<SR3_SensorInfo> infos;
  for (const auto& s : sc.sim.sensors())
    infos.push_back(s.info());
  const SR3_RobotInfo info = simrob3d::robot_info(sc.sim, infos, "", 0, false);
  return abi::robot_from_abi(info);
}

// MRPT's filter fed the frames: one update per frame, as the localizer module makes.
class MrptAnchor {
 public:
  MrptAnchor(const maps::GridMap& grid, const std::vector<SensorFrame>& frames)
      : grid_(std::make_shared<mrpt::maps::COccupancyGridMap2D>(grid.to_mrpt())) {
    grid_->likelihoodOptions.likelihoodMethod =
        mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
    filter_.m_options.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
    filter_.m_options.resamplingMethod = mrpt::bayes::CParticleFilter::prSystematic;
    filter_.m_options.adaptiveSampleSize = false;
    mrpt::obs::CActionRobotMovement2D::TMotionModelOptions motion;
    motion.modelSelection = mrpt::obs::CActionRobotMovement2D::mmGaussian;
    for (const auto& f : frames)
      inputs_.push_back({actions_of(f, motion), scan_of(f)});
  }

  // The whole replay from the start pose; returns the last estimate's x, so that nothing is
  // optimised away.
  double replay(const mrpt::math::TPose2D& start) {
    mrpt::random::getRandomGenerator().randomize(kSeed);
    mrpt::slam::CMonteCarloLocalization2D pdf(kParticles);
    pdf.options.metricMap = grid_;
    pdf.resetDeterministic(start, kParticles);
    for (auto& [actions, frame] : inputs_)
      filter_.executeOn(pdf, &actions, &frame);
    return pdf.getMeanVal().x();
  }

  std::size_t cycles() const { return inputs_.size(); }

 private:
  static constexpr std::size_t kParticles = 1000;
  static constexpr double kMaxRange = 1.0;

  static mrpt::obs::CActionCollection actions_of(
      const SensorFrame& f, const mrpt::obs::CActionRobotMovement2D::TMotionModelOptions& m) {
    mrpt::obs::CActionRobotMovement2D move;
    move.computeFromOdometry(mrpt::poses::CPose2D(f.odometry.dx, f.odometry.dy, f.odometry.dtheta),
                             m);
    mrpt::obs::CActionCollection actions;
    actions.insert(move);
    return actions;
  }

  // The ring's readings in sensor order as the beams of one scan round the robot.
  static mrpt::obs::CSensoryFrame scan_of(const SensorFrame& f) {
    auto scan = mrpt::obs::CObservation2DRangeScan::Create();
    scan->aperture = static_cast<float>(2 * 3.14159265358979323846);
    scan->rightToLeft = true;
    scan->maxRange = static_cast<float>(kMaxRange);
    scan->resizeScan(f.readings.size());
    for (std::size_t i = 0; i < f.readings.size(); ++i) {
      scan->setScanRange(i, static_cast<float>(f.readings[i].range));
      scan->setScanRangeValidity(i, f.readings[i].range < kMaxRange);
    }
    mrpt::obs::CSensoryFrame frame;
    frame.insert(scan);
    return frame;
  }

  std::shared_ptr<mrpt::maps::COccupancyGridMap2D> grid_;
  mrpt::bayes::CParticleFilter filter_;
  std::vector<std::pair<mrpt::obs::CActionCollection, mrpt::obs::CSensoryFrame>> inputs_;
};

}  // namespace

TEST_CASE("HyCAR controller: time per cycle over the Trinity tour, lock-step",
          "[bench][controller]") {
  auto sc = experiment::ExperimentScenario::load(kScenario);
  // The run goes on past the mission's end, the robot standing still, so that a replay whose
  // frames are read back rounded from cycles.csv, and which may finish a few cycles later than
  // the run did, still has frames to finish on.
  sc.sim.run.stop_when_finished = false;
  sc.sim.run.cycles = 2400;
  const fs::path out = fs::temp_directory_path() / "hycar-bench" / "controller-tour";
  experiment::run_scenario(sc, kSeed, out);
  const auto frames = frames_of(out / "cycles.csv");
  REQUIRE(!frames.empty());
  REQUIRE(frames.size() <= static_cast<std::size_t>(sc.sim.run.cycles));
  const RobotModel robot = robot_of(sc);
  std::ostringstream text;
  sc.write(text);
  const auto file = config::ConfigFile::from_text(text.str(), kScenario.string());

  // The anchor first: its per-cycle time is what the controller's is compared with below.
  const auto env =
      maps::Environment::build(fs::path(HYCAR_SOURCE_DIR) / "maps/trinity.dxf", {}, false);
  MrptAnchor anchor(env.grid, frames);
  const mrpt::math::TPose2D start(sc.sim.robot.start_x, sc.sim.robot.start_y,
                                  sc.sim.robot.start_theta_deg * 3.14159265358979323846 / 180);
  const auto anchor_start = std::chrono::steady_clock::now();
  anchor.replay(start);
  const double anchor_ms =
      1000 *
      std::chrono::duration<double>(std::chrono::steady_clock::now() - anchor_start).count() /
      static_cast<double>(anchor.cycles());
  std::printf("MRPT pf-localization anchor: %.3f ms per update over all %zu cycles\n", anchor_ms,
              anchor.cycles());
  BENCHMARK("anchor: MRPT CMonteCarloLocalization2D, 1000 particles, 16-beam scan, every frame") {
    return anchor.replay(start);
  };

  for (const bool threaded : {false, true}) {
    auto config = controller::HycarConfig::load(file, kScenario.parent_path());
    config.hycar.threaded = threaded;
    controller::HycarController brain(robot, config, module_seed(kSeed, kControllerStream));
    // The mission proper ends when the sequencer says finished; the robot stands still after.
    double s = 0, mission_s = 0;
    std::size_t mission_cycles = 0;
    bool finished = false;
    for (const auto& f : frames) {
      const auto start = std::chrono::steady_clock::now();
      brain.step(f);
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      s += dt;
      if (!finished) {
        mission_s += dt;
        ++mission_cycles;
        finished = brain.telemetry().rfind("finished,", 0) == 0;
      }
    }
    const double all_ms = 1000 * s / static_cast<double>(frames.size());
    std::printf(
        "%s: %.3f ms per cycle over the mission's %zu cycles, %.3f over all %zu (%.2fx "
        "the anchor)",
        threaded ? "threaded" : "one thread",
        1000 * mission_s / static_cast<double>(mission_cycles), mission_cycles, all_ms,
        frames.size(), all_ms / anchor_ms);
    for (const auto& [name, busy] : brain.module_seconds())
      std::printf(", %s %.1f %%", name.c_str(), 100 * busy / s);
    std::printf("\n");
    CHECK(finished);  // the replay flew the whole mission

    BENCHMARK_ADVANCED(threaded ? "whole mission, threaded" : "whole mission, one thread")
    (Catch::Benchmark::Chronometer meter) {
      controller::HycarController fresh(robot, config, module_seed(kSeed, kControllerStream));
      meter.measure([&] {
        for (const auto& f : frames)
          fresh.step(f);
      });
    };
  }
}
