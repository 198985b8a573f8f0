// Expected sonar ranges for the localizer (issue 4 §2, §8): the precomputed table against
// MRPT's own COccupancyGridMap2D::sonarSimulator for the same 1000 poses x 16 cones in the
// arena at 1 cm. Target: the table at least 100x faster.
#include <catch2/catch.hpp>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/poses/CPose2D.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "hycar/localizer/distance_field.h"
#include "hycar/localizer/expected_range_table.h"
#include "hycar/localizer/localizer.h"
#include "hycar/maps/environment.h"

namespace {

constexpr int kSonars = 16;
constexpr double kSonarAperture = 30 * std::numbers::pi / 180;

struct Pose {
  double x, y, phi;
};

std::vector<Pose> free_poses(const hycar::maps::GridMap& grid, int n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(grid.x_min(),
                                            grid.x_min() + grid.width() * grid.resolution());
  std::uniform_real_distribution<double> uy(grid.y_min(),
                                            grid.y_min() + grid.height() * grid.resolution());
  std::uniform_real_distribution<double> ua(-std::numbers::pi, std::numbers::pi);
  std::vector<Pose> poses;
  while (static_cast<int>(poses.size()) < n) {
    const Pose p{ux(rng), uy(rng), ua(rng)};
    if (grid.is_free(grid.cell_x(p.x), grid.cell_y(p.y)))
      poses.push_back(p);
  }
  return poses;
}

}  // namespace

TEST_CASE("expected sonar ranges: table against MRPT's sonarSimulator", "[bench][localizer]") {
  const auto env = hycar::maps::Environment::build(
      std::filesystem::path(HYCAR_SOURCE_DIR) / "maps/trinity.dxf", {}, false);
  const auto build_start = std::chrono::steady_clock::now();
  const auto table = hycar::localizer::ExpectedRangeTable::build(env.grid, kSonarAperture, 1.0, 72,
                                                                 std::size_t{1} << 30);
  const double build_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();
  const auto poses = free_poses(env.grid, 1000);

  const auto mrpt_grid = env.grid.to_mrpt();
  mrpt::obs::CObservationRange sonars;
  sonars.minSensorDistance = 0.01f;
  sonars.maxSensorDistance = 1.0f;
  sonars.sensorConeApperture = static_cast<float>(kSonarAperture);
  for (int i = 0; i < kSonars; ++i) {
    mrpt::obs::CObservationRange::TMeasurement m;
    m.sensorID = static_cast<uint16_t>(i);
    m.sensorPose = mrpt::math::TPose3D(0, 0, 0, 2 * std::numbers::pi * i / kSonars, 0, 0);
    sonars.sensedData.push_back(m);
  }

  auto table_pass = [&] {
    double sum = 0;
    for (const auto& p : poses) {
      for (int i = 0; i < kSonars; ++i)
        sum += table->expected(p.x, p.y, p.phi + 2 * std::numbers::pi * i / kSonars);
    }
    return sum;
  };
  auto mrpt_pass = [&] {
    double sum = 0;
    for (const auto& p : poses) {
      mrpt_grid.sonarSimulator(sonars, mrpt::poses::CPose2D(p.x, p.y, p.phi));
      for (const auto& m : sonars.sensedData)
        sum += m.sensedDistance;
    }
    return sum;
  };
  auto time_of = [](auto&& f, int reps) {
    const auto start = std::chrono::steady_clock::now();
    double sink = 0;
    for (int r = 0; r < reps; ++r)
      sink += f();
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::pair{s / reps, sink};
  };
  // Agreement. sonarSimulator takes the minimum over the rays that echo, but starts that minimum
  // from its first ray whether or not it echoed, so a cone whose first ray runs out of range
  // reads 0 (and an empty cone never reads max). The comparison therefore uses MRPT's own ray
  // caster, simulateScanRay, over the same rays sonarSimulator casts, with a ray that does not
  // echo counting as max range. MRPT's ray takes max_range / resolution steps of
  // RAYTRACE_STEP_SIZE_IN_CELL_UNITS (0.8) cells, so it stops at 0.8 m for a 1 m sensor; it is
  // given the reach that makes its steps span the full metre.
  const double reach = 1.0 / mrpt::maps::COccupancyGridMap2D::RAYTRACE_STEP_SIZE_IN_CELL_UNITS;
  const int n_rays = static_cast<int>(std::lround(1 + kSonarAperture / (std::numbers::pi / 180)));
  auto mrpt_cone = [&](const Pose& p, double heading) {
    double nearest = 1.0;
    double direction = heading - kSonarAperture / 2;
    for (int r = 0; r < n_rays; ++r, direction += kSonarAperture / n_rays) {
      float range = 0;
      bool valid = false;
      mrpt_grid.simulateScanRay(p.x, p.y, direction, range, valid, reach, 0.5f);
      if (valid)
        nearest = std::min(nearest, static_cast<double>(range));
    }
    return nearest;
  };
  int both_max = 0, table_only_max = 0, mrpt_only_max = 0, both_echo = 0, within_2cm = 0;
  double abs_diff = 0;
  for (const auto& p : poses) {
    for (int i = 0; i < kSonars; ++i) {
      const double heading = p.phi + 2 * std::numbers::pi * i / kSonars;
      const double t = table->expected(p.x, p.y, heading);
      const double m = mrpt_cone(p, heading);
      const bool t_max = t >= 0.999, m_max = m >= 0.999;
      both_max += t_max && m_max;
      table_only_max += t_max && !m_max;
      mrpt_only_max += m_max && !t_max;
      if (!t_max && !m_max) {
        ++both_echo;
        abs_diff += std::abs(t - m);
        within_2cm += std::abs(t - m) <= 0.02 ? 1 : 0;
      }
    }
  }
  std::printf(
      "agreement with MRPT's rays: both empty %d, only table empty %d, only MRPT empty %d; both "
      "echo %d, mean |difference| %.4f m, %.1f %% within 2 cm\n",
      both_max, table_only_max, mrpt_only_max, both_echo, abs_diff / std::max(1, both_echo),
      100.0 * within_2cm / std::max(1, both_echo));
  const auto [table_s, t_sum] = time_of(table_pass, 20);
  const auto [mrpt_s, m_sum] = time_of(mrpt_pass, 3);
  std::printf(
      "table: build %.2f s, %.1f MiB, stride %d; 1000 poses x 16 sonars: %.3f ms\n"
      "MRPT sonarSimulator, same poses and cones: %.3f ms -> table %.0fx faster\n"
      "mean expected range: table %.4f m, MRPT %.4f m\n",
      build_s, table->bytes() / 1048576.0, table->stride(), table_s * 1e3, mrpt_s * 1e3,
      mrpt_s / table_s, t_sum / 20 / 16000, m_sum / 3 / 16000);
  BENCHMARK("table, 1000 poses x 16 sonars") {
    return table_pass();
  };
  BENCHMARK("MRPT sonarSimulator, 1000 poses x 16 sonars") {
    return mrpt_pass();
  };
}

namespace {

// The paper's robot: 16 sonars of 30 degrees, 1 to 100 cm, on a 4 cm ring.
std::vector<hycar::localizer::RangeSensorMount> paper_sonars() {
  std::vector<hycar::localizer::RangeSensorMount> mounts;
  for (int i = 0; i < kSonars; ++i) {
    const double a = 2 * std::numbers::pi * i / kSonars;
    mounts.push_back({i, 0.04 * std::cos(a), 0.04 * std::sin(a), a, kSonarAperture, 0.01, 1.0});
  }
  return mounts;
}

// Drives a localizer along a straight line with readings the map predicts plus 5 % noise, one
// update per call, as the simulator would feed it.
struct StraightDrive {
  hycar::localizer::Localizer& localizer;
  mrpt::math::TPose2D truth;
  double step;
  std::mt19937_64 rng{11};
  int updates = 0;

  std::size_t operator()() {
    // Back and forth over a metre, so a long benchmark never leaves the corridor.
    const double dir = (updates++ / static_cast<int>(1.0 / step)) % 2 == 0 ? 1.0 : -1.0;
    truth.x += dir * step * std::cos(truth.phi);
    truth.y += dir * step * std::sin(truth.phi);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<hycar::localizer::RangeReading> readings;
    const auto& model = localizer.observation_model();
    for (int i = 0; i < static_cast<int>(model.mounts().size()); ++i) {
      const double e = model.expected(i, truth);
      const double max = model.mounts()[i].max_range;
      readings.push_back({model.mounts()[i].id,
                          e >= max - 1e-3 ? max : std::min(max, e * (1 + 0.05 * noise(rng)))});
    }
    return localizer.update({dir * step, 0, 0}, readings).filtered.size();
  }
};

// Times `blocks` blocks of `per_block` calls and prints the fastest and the median block's time
// per call: on a shared machine the median shows the typical cost, the fastest what the code
// costs when nothing else competes for the core.
template <typename F>
void time_blocks(const char* what, int blocks, int per_block, F&& call) {
  std::vector<double> ms;
  for (int b = 0; b < blocks; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < per_block; ++i)
      call();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count() /
                 per_block);
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%s: %d x %d calls, per call: fastest block %.3f ms, median block %.3f ms\n", what,
              blocks, per_block, ms.front(), ms[ms.size() / 2]);
}

}  // namespace

TEST_CASE("localizer: one full update in the arena at 1 cm", "[bench][localizer]") {
  const auto env = hycar::maps::Environment::build(
      std::filesystem::path(HYCAR_SOURCE_DIR) / "maps/trinity.dxf", {}, false);
  hycar::localizer::LocalizerOptions o;
  o.enabled = true;
  o.particles = 1000;
  o.init_pose = "2.23 1.14 90";
  // Every stage in every update: the distance filter whether localized or not, and resampling
  // whatever the effective sample size.
  o.resample_ess = 1.0;
  hycar::localizer::SonarModelOptions m;
  m.filter_when = hycar::localizer::FilterWhen::Always;
  hycar::localizer::Localizer localizer(o, m, env.grid, paper_sonars(), 1);
  StraightDrive drive{localizer, {2.23, 1.14, std::numbers::pi / 2}, 0.01};
  for (int i = 0; i < 50; ++i)
    drive();
  time_blocks("arena updates (readings made by the same loop)", 20, 100, drive);
  const auto& s = localizer.state();
  std::printf("after them: error %.4f m, localized %d, particles %d, tables %.1f MiB\n",
              std::hypot(s.estimate.pose.x - drive.truth.x, s.estimate.pose.y - drive.truth.y),
              s.localized ? 1 : 0, s.particles,
              localizer.observation_model().table_bytes() / 1048576.0);
  BENCHMARK("update: motion, 16000 expected ranges, weights, distance filter, resampling") {
    return drive();
  };
}

TEST_CASE("localizer: one update in office.dxf at 5 cm", "[bench][localizer]") {
  // config/office.ini's maps: 5 cm cells, a 25 cm robot radius. The robot: a person-sized base
  // with 16 sonars of 30 degrees reading 10 cm to 3 m on a 20 cm ring.
  hycar::maps::MapsConfig maps;
  maps.grid.resolution = 0.05;
  maps.grid.robot_radius = 0.25;
  maps.topology.min_region_area = 2.0;
  const auto env = hycar::maps::Environment::build(
      std::filesystem::path(HYCAR_SOURCE_DIR) / "maps/office.dxf", maps, false);
  std::vector<hycar::localizer::RangeSensorMount> sonars;
  for (int i = 0; i < kSonars; ++i) {
    const double a = 2 * std::numbers::pi * i / kSonars;
    sonars.push_back({i, 0.2 * std::cos(a), 0.2 * std::sin(a), a, kSonarAperture, 0.1, 3.0});
  }
  // Start in a corridor, not the lobby: at least a metre clear in every direction, so that a
  // metre's drive either way stays in free space, and walls within the sonars' reach.
  const hycar::localizer::DistanceField field(env.grid);
  const float wanted = static_cast<float>(1.2 / env.grid.resolution());
  int best_x = 1, best_y = 1;
  float best = 1e9f;
  for (int iy = 1; iy < field.height() - 1; ++iy) {
    for (int ix = 1; ix < field.width() - 1; ++ix) {
      const float off = std::abs(field.clearance(ix, iy) - wanted);
      if (field.is_free(ix, iy) && off < best) {
        best = off;
        best_x = ix;
        best_y = iy;
      }
    }
  }
  const double x0 = env.grid.x_min() + (best_x - 0.5) * env.grid.resolution();
  const double y0 = env.grid.y_min() + (best_y - 0.5) * env.grid.resolution();
  hycar::localizer::LocalizerOptions o;
  o.enabled = true;
  o.particles = 1000;
  o.init_pose = std::to_string(x0) + " " + std::to_string(y0) + " 0";
  o.init_sigma_xy = 0.1;
  o.resample_ess = 1.0;
  hycar::localizer::SonarModelOptions m;
  m.filter_when = hycar::localizer::FilterWhen::Always;
  const auto build_start = std::chrono::steady_clock::now();
  hycar::localizer::Localizer localizer(o, m, env.grid, sonars, 1);
  const double build_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();
  StraightDrive drive{localizer, {x0, y0, 0}, 0.05};
  for (int i = 0; i < 20; ++i)
    drive();
  time_blocks("office updates", 10, 50, drive);
  const auto& s = localizer.state();
  std::printf(
      "office 5 cm (%dx%d cells): tables %.1f MiB built in %.1f s; error %.3f m, localized %d\n",
      env.grid.width(), env.grid.height(), localizer.observation_model().table_bytes() / 1048576.0,
      build_s, std::hypot(s.estimate.pose.x - drive.truth.x, s.estimate.pose.y - drive.truth.y),
      s.localized ? 1 : 0);
  BENCHMARK("office update: 1000 particles x 16 sonars, all stages") {
    return drive();
  };
}
