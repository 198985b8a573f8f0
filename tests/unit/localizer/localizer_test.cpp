#include "hycar/localizer/localizer.h"

#include <catch2/catch.hpp>

#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/random/RandomGenerators.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "hycar/core/input_error.h"
#include "hycar/localizer/observation_model.h"
#include "hycar/localizer/sonar_mcl.h"
#include "hycar/localizer/sonar_model_options.h"
#include "support/l_room_rig.h"
#include "support/sonar_robot.h"

using hycar::localizer::Localizer;
using hycar::localizer::LocalizerOptions;
using hycar::localizer::LocalizerState;
using hycar::localizer::ObservationModel;
using hycar::localizer::Odometry;
using hycar::localizer::SonarMcl;
using hycar::localizer::SonarModelOptions;
using hycar::test::compose;
using hycar::test::correct;
using hycar::test::distance_to_box;
using hycar::test::distance_xy;
using hycar::test::global_options;
using hycar::test::heading_error;
using hycar::test::kDeg;
using hycar::test::kPathA;
using hycar::test::kPathB;
using hycar::test::kStartA;
using hycar::test::kStartB;
using hycar::test::local_options;
using hycar::test::odometry_of;
using hycar::test::pose_text;
using hycar::test::RangeSimulator;
using hycar::test::Rig;
using hycar::test::rig;
using hycar::test::same;
using mrpt::math::TPose2D;

TEST_CASE("localizer: the test paths stay in the robot's free space", "[localizer]") {
  // Guards the tests below: a path through a wall would make their results meaningless.
  const Rig& r = rig();
  for (const auto& [start, legs] : {std::pair{kStartA, kPathA}, std::pair{kStartB, kPathB}}) {
    TPose2D p = start;
    REQUIRE(r.grid.is_cspace_free(r.grid.cell_x(p.x), r.grid.cell_y(p.y)));
    for (const Odometry& o : odometry_of(legs)) {
      p = compose(p, o);
      INFO(pose_text(p));
      REQUIRE(r.grid.is_cspace_free(r.grid.cell_x(p.x), r.grid.cell_y(p.y)));
    }
  }
}

TEST_CASE("localizer: readings score the true pose above displaced ones", "[localizer]") {
  const Rig& r = rig();
  const std::vector<TPose2D> truths{{0.24, 0.24, 0.0},
                                    {0.70, 0.30, 90 * kDeg},
                                    {0.60, 0.80, 200 * kDeg},
                                    {1.20, 0.25, -30 * kDeg},
                                    {0.15, 0.60, 45 * kDeg}};
  // The Localizer's own observation model: the tables it builds, the beam model it scores with.
  Localizer loc(local_options(truths[0]), SonarModelOptions{}, r.grid, hycar::test::sonar_ring(),
                1);
  const ObservationModel& model = loc.observation_model();
  const auto log_likelihood = [&](const std::vector<hycar::localizer::RangeReading>& readings,
                                  const TPose2D& at) {
    double sum = 0;
    for (const hycar::localizer::RangeReading& z : readings) {
      const int m = model.mount_index(z.sensor_id);
      sum += model.model(m).log_likelihood(z.range, model.expected(m, at));
    }
    return sum;
  };

  for (const TPose2D& truth : truths) {
    const auto readings = r.sim.read(truth);
    std::vector<TPose2D> displaced;
    for (const double d : {0.05, 0.10}) {
      for (int k = 0; k < 8; ++k) {
        const double a = k * 45 * kDeg;
        displaced.push_back({truth.x + d * std::cos(a), truth.y + d * std::sin(a), truth.phi});
      }
    }
    displaced.push_back({truth.x, truth.y, truth.phi + 20 * kDeg});
    displaced.push_back({truth.x, truth.y, truth.phi - 20 * kDeg});

    const double at_truth = log_likelihood(readings, truth);
    for (const TPose2D& p : displaced) {
      INFO("truth " << pose_text(truth) << ", displaced " << pose_text(p));
      CHECK(log_likelihood(readings, p) < at_truth);
    }

    // The same ordering through the particle filter's weight update, with no motion.
    SonarMcl pdf(model);
    std::size_t next = 0;
    pdf.reset(displaced.size() + 1, [&] { return next++ == 0 ? truth : displaced[next - 2]; });
    pdf.set_readings(readings, false, 0.99);
    mrpt::bayes::CParticleFilter::TParticleFilterOptions pf;
    pdf.prediction_and_update_pfStandardProposal(nullptr, nullptr, pf);
    REQUIRE(pdf.last_update().mounts.size() == readings.size());
    const auto& cloud = pdf.cloud();
    REQUIRE(cloud.size() == displaced.size() + 1);
    for (std::size_t i = 1; i < cloud.size(); ++i) {
      INFO("truth " << pose_text(truth) << ", displaced " << pose_text(cloud[i].d));
      CHECK(cloud[i].log_w < cloud[0].log_w);
    }
  }
}

TEST_CASE("localizer: the distance filter leaves out readings of an unmapped box", "[localizer]") {
  const Rig& r = rig();
  const TPose2D truth{0.70, 0.24, 0.0};
  // 15 cm ahead of the robot, in free space, not in the map.
  const double bx0 = 0.85, by0 = 0.19, bx1 = 0.90, by1 = 0.29;
  RangeSimulator with_box = r.sim;
  with_box.add_box(bx0, by0, bx1, by1);
  const auto clear = r.sim.read(truth);
  const auto blocked = with_box.read(truth);
  std::set<int> shadowed;
  for (std::size_t i = 0; i < clear.size(); ++i) {
    if (blocked[i].range < clear[i].range - 0.05)
      shadowed.insert(blocked[i].sensor_id);
  }
  // The fixture itself: a few sonars see the box, most do not.
  REQUIRE(shadowed.size() >= 2);
  REQUIRE(shadowed.size() <= 5);

  const auto check_filtered = [&](const LocalizerState& s) {
    std::set<int> ids;
    for (const auto& f : s.filtered) {
      ids.insert(f.sensor_id);
      INFO("sensor " << f.sensor_id << " range " << f.range << " hit " << f.hit_x << " "
                     << f.hit_y);
      CHECK(f.p_short > SonarModelOptions{}.gamma);
      // Along the sonar's axis at the measured range: within the cone's half width of the box.
      CHECK(distance_to_box(f.hit_x, f.hit_y, bx0, by0, bx1, by1) < 0.04);
    }
    CHECK(ids == shadowed);
  };

  SECTION("filter_when = always filters from the first update") {
    SonarModelOptions m;
    m.filter_when = hycar::localizer::FilterWhen::Always;
    Localizer loc(local_options(truth), m, r.grid, hycar::test::sonar_ring(), 4);
    check_filtered(loc.update({}, blocked));
  }
  SECTION("filter_when = localized waits for localization") {
    Localizer loc(local_options(truth), SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 4);
    // Not localized before the first update: the box readings are scored, not filtered.
    CHECK(loc.update({}, blocked).filtered.empty());
    int updates = 0;
    while (!loc.state().localized && updates < 20) {
      loc.update({}, clear);
      ++updates;
    }
    REQUIRE(loc.state().localized);
    CHECK(loc.update({}, clear).filtered.empty());
    check_filtered(loc.update({}, blocked));
  }
}

TEST_CASE("localizer: a wall the map lacks is no wrong pose unless the filter counts against it",
          "[localizer]") {
  const Rig& r = rig();
  const TPose2D truth{0.70, 0.24, 0.0};
  // Across the whole bottom arm, 15 cm ahead: the front sonars all see a wall the map lacks.
  RangeSimulator with_wall = r.sim;
  with_wall.add_box(0.85, 0.0, 0.88, 0.5);
  const auto clear = r.sim.read(truth);
  const auto blocked = with_wall.read(truth);
  const auto run = [&](hycar::localizer::FilteredInMatch mode, double share) {
    LocalizerOptions o = local_options(truth);
    o.filtered_in_match = mode;
    o.filtered_match_share = share;
    Localizer loc(o, SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 4);
    for (int i = 0; i < 20 && !loc.state().localized; ++i)
      loc.update({}, clear);
    REQUIRE(loc.state().localized);
    // The filter does see the wall: the front sonars' readings are left out.
    CHECK(loc.update({}, blocked).filtered.size() >= 3);
    int restarts = 0;
    for (int i = 0; i < 3 * o.relocalize_after; ++i)
      restarts += loc.update({}, blocked).relocalizing ? 1 : 0;
    return std::pair{restarts, loc.state()};
  };
  // Counted against the pose, the wall's readings drop the match below localized_match and
  // global localization restarts, from a pose that was right.
  CHECK(run(hycar::localizer::FilteredInMatch::Always, 0.5).first > 0);
  // So they are when any share of the scan left out is enough.
  CHECK(run(hycar::localizer::FilteredInMatch::WhenMost, 0.0).first > 0);
  // Judged by the readings it kept, the localizer keeps the pose.
  const auto [restarts, state] = run(hycar::localizer::FilteredInMatch::WhenMost, 0.5);
  CHECK(restarts == 0);
  CHECK(state.localized);
  CHECK(correct(state, truth, 0.03, 5 * kDeg));
}

TEST_CASE("localizer: a fix from a global draw is on probation for probation_m travelled",
          "[localizer]") {
  const Rig& r = rig();
  LocalizerOptions o = global_options(1000);
  o.probation_m = 0.5;
  Localizer loc(o, SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 1);
  TPose2D truth = kStartA;
  double travelled = 0;  // while localized
  int updates = 0, ended = -1;
  for (const Odometry& step : odometry_of(kPathA)) {
    truth = compose(truth, step);
    const LocalizerState& s = loc.update(step, r.sim.read(truth));
    REQUIRE_FALSE(s.relocalizing);
    ++updates;
    INFO("update " << updates << ", travelled localized " << travelled << " m");
    // The flag is the one the update scored with: it ends on the update after the distance.
    if (travelled < o.probation_m)
      CHECK(s.on_probation);
    else if (ended < 0)
      ended = updates;
    if (ended > 0)
      CHECK_FALSE(s.on_probation);
    if (s.localized)
      travelled += std::hypot(step.dx, step.dy);
  }
  CHECK(ended > 0);
  // Told its pose, the localizer puts nothing on probation.
  Localizer told(local_options(kStartA), SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 1);
  CHECK_FALSE(told.update({}, r.sim.read(kStartA)).on_probation);
}

TEST_CASE("localizer: on probation, a wall the map lacks counts against the fix", "[localizer]") {
  const Rig& r = rig();
  const auto restarts_with = [&](double probation_m) {
    LocalizerOptions o = global_options(1000);
    o.probation_m = probation_m;
    Localizer loc(o, SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 2);
    TPose2D truth = kStartA;
    for (const Odometry& step : odometry_of(kPathA)) {
      truth = compose(truth, step);
      loc.update(step, r.sim.read(truth));
    }
    REQUIRE(loc.state().localized);
    REQUIRE(correct(loc.state(), truth));
    REQUIRE(loc.state().on_probation == (probation_m > 0));
    // Path A ends in the upper arm heading west: 15 cm ahead and 15 cm behind, across the whole
    // arm, walls the map lacks. The filter leaves out 6 of the 16 readings, fewer than half.
    RangeSimulator with_wall = r.sim;
    with_wall.add_box(truth.x - 0.18, 0.5, truth.x - 0.15, 1.0);
    with_wall.add_box(truth.x + 0.15, 0.5, truth.x + 0.18, 1.0);
    const auto blocked = with_wall.read(truth);
    int restarts = 0;
    for (int i = 0; i < 3 * o.relocalize_after; ++i)
      restarts += loc.update({}, blocked).relocalizing ? 1 : 0;
    return restarts;
  };
  // A fix not yet proven by travel is given up as a wrong one would be...
  CHECK(restarts_with(10.0) > 0);
  // ...while past probation the same wall is taken for an unmapped obstacle (filtered_match_share).
  CHECK(restarts_with(0.0) == 0);
}

TEST_CASE("localizer: global localization converges in the L-shaped room", "[localizer]") {
  const Rig& r = rig();
  // First update both localized and within 5 cm / 10 deg, 1000 particles, seeds 1, 2, 3:
  // observed 10, 26, 15 (at most 57 over seeds 1..12 and recent versions of the library). The
  // bound leaves half as much again over the slowest seen; the path has 159 updates, so tracking
  // is checked over the rest of it.
  constexpr int kBound = 90;
  for (const std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    Localizer loc(global_options(1000), SonarModelOptions{}, r.grid, hycar::test::sonar_ring(),
                  seed);
    TPose2D truth = kStartA;
    int found = -1, update = 0, lost = 0;
    double worst_xy = 0, worst_heading = 0;
    for (const Odometry& o : odometry_of(kPathA)) {
      truth = compose(truth, o);
      const LocalizerState& s = loc.update(o, r.sim.read(truth));
      ++update;
      if (found < 0 && s.localized && correct(s, truth))
        found = update;
      // Settled tracking with exact odometry and readings: observed at most 2.4 cm and 2 deg
      // (seeds 1..3; 3.3 cm over seeds 1..12).
      if (found > 0 && update > found + 10) {
        worst_xy = std::max(worst_xy, distance_xy(s.estimate.pose, truth));
        worst_heading = std::max(worst_heading, heading_error(s.estimate.pose, truth));
        lost += s.localized ? 0 : 1;
      }
    }
    CHECK(found > 0);
    CHECK(found <= kBound);
    CHECK(worst_xy < 0.04);
    CHECK(worst_heading < 5 * kDeg);
    CHECK(lost == 0);
  }
}
