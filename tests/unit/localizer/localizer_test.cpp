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
#include "support/sonar_robot.h"

using hycar::InputError;
using hycar::localizer::Localizer;
using hycar::localizer::LocalizerOptions;
using hycar::localizer::LocalizerState;
using hycar::localizer::ObservationModel;
using hycar::localizer::Odometry;
using hycar::localizer::SonarMcl;
using hycar::localizer::SonarModelOptions;
using hycar::test::compose;
using hycar::test::distance_to_box;
using hycar::test::distance_xy;
using hycar::test::heading_error;
using hycar::test::kDeg;
using hycar::test::Leg;
using hycar::test::odometry_of;
using hycar::test::RangeSimulator;
using mrpt::math::TPose2D;

namespace {

std::string pose_text(const TPose2D& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.4f %.4f %.3f", p.x, p.y, p.phi / kDeg);
  return buf;
}

LocalizerOptions local_options(const TPose2D& at, int particles = 500) {
  LocalizerOptions o;
  o.particles = particles;
  o.init = hycar::localizer::InitMode::Local;
  o.init_pose = pose_text(at);
  return o;
}

LocalizerOptions global_options(int particles) {
  LocalizerOptions o;
  o.particles = particles;
  o.init = hycar::localizer::InitMode::Global;
  return o;
}

// Along the bottom arm, a little back, up the left arm and west above the pillar: 159 updates
// through places the sonars tell apart and places they hardly do.
const TPose2D kStartA{0.16, 0.24, 0};
const std::vector<Leg> kPathA{{.forward = 1.10},   {.turn = 90 * kDeg}, {.forward = 0.10},
                              {.turn = 90 * kDeg}, {.forward = 0.56},   {.turn = -90 * kDeg},
                              {.forward = 0.50},   {.turn = 90 * kDeg}, {.forward = 0.20}};

// From the upper arm facing west, south past the pillar and east along the bottom: 95 updates.
const TPose2D kStartB{0.62, 0.86, 180 * kDeg};
const std::vector<Leg> kPathB{{.forward = 0.12},
                              {.turn = 90 * kDeg},
                              {.forward = 0.62},
                              {.turn = 90 * kDeg},
                              {.forward = 0.80}};

// Built once: the map is read-only and every Localizer builds its own table from the grid.
struct Rig {
  hycar::maps::PolygonMap map = hycar::test::l_room();
  hycar::maps::GridMap grid = hycar::test::grid_of(map);
  RangeSimulator sim{map, hycar::test::sonar_ring()};
};

const Rig& rig() {
  static const Rig r;
  return r;
}

bool correct(const LocalizerState& s, const TPose2D& truth, double xy = 0.05,
             double heading = 10 * kDeg) {
  return distance_xy(s.estimate.pose, truth) < xy &&
         heading_error(s.estimate.pose, truth) < heading;
}

// The estimates of a global localization along the first `updates` steps of path A.
std::vector<TPose2D> run_global(std::uint64_t seed, int updates = 40) {
  const Rig& r = rig();
  Localizer loc(global_options(500), SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), seed);
  std::vector<TPose2D> out;
  TPose2D truth = kStartA;
  const auto odometry = odometry_of(kPathA);
  for (int i = 0; i < updates; ++i) {
    truth = compose(truth, odometry[i]);
    out.push_back(loc.update(odometry[i], r.sim.read(truth)).estimate.pose);
  }
  return out;
}

bool same(const std::vector<TPose2D>& a, const std::vector<TPose2D>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].phi != b[i].phi)
      return false;
  }
  return true;
}

}  // namespace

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

namespace {

struct Kidnap {
  bool contradicted = false;  // not localized on the first update after the kidnap
  int searched = -1;          // update after the kidnap that searched around the last good pose
  int relocalized = -1;       // update after the kidnap that restarted global localization
  int recovered = -1;         // first update after the kidnap localized at the new pose
  std::vector<int> localized_while_wrong;
  LocalizerState last;
  TPose2D truth;
};

// Tracks 30 updates of path A from a local initialisation, then carries the robot to the start
// of path B without a word from the encoders, and follows path B.
Kidnap kidnap(const LocalizerOptions& o, std::uint64_t seed) {
  const Rig& r = rig();
  Localizer loc(o, SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), seed);
  TPose2D truth = kStartA;
  const auto a = odometry_of(kPathA);
  for (int i = 0; i < 30; ++i) {
    truth = compose(truth, a[i]);
    loc.update(a[i], r.sim.read(truth));
  }
  REQUIRE(loc.state().localized);
  REQUIRE(correct(loc.state(), truth, 0.03, 5 * kDeg));

  Kidnap out;
  truth = kStartB;
  auto b = odometry_of(kPathB);
  b.insert(b.begin(), Odometry{});
  int k = 0;
  for (const Odometry& od : b) {
    truth = compose(truth, od);
    const LocalizerState& s = loc.update(od, r.sim.read(truth));
    ++k;
    if (k == 1)
      out.contradicted = !s.localized;
    if (s.localized && !correct(s, truth))
      out.localized_while_wrong.push_back(k);
    if (out.searched < 0 && s.searching)
      out.searched = k;
    if (out.relocalized < 0 && s.relocalizing)
      out.relocalized = k;
    if (out.recovered < 0 && s.localized && correct(s, truth))
      out.recovered = k;
  }
  out.last = loc.state();
  out.truth = truth;
  return out;
}

}  // namespace

// Recovery after a restart is usually quick, but a restarted cloud may first settle on a
// wrong pose the scans do not tell apart, and then needs one more restart: that is the tail
// these tests allow, over eight seeds rather than one, so that a single lucky or unlucky seed
// neither hides nor fakes a regression.
constexpr int kKidnapSeeds = 8;

TEST_CASE("localizer: a kidnapped robot is re-localized", "[localizer]") {
  LocalizerOptions o = local_options(kStartA, 1000);
  // Without renewal only re-localization can recover, which is what this test is about.
  o.renewal = hycar::localizer::Renewal::None;
  // As the Table 1 runs: every reading the filter leaves out counts against the pose.
  o.filtered_in_match = hycar::localizer::FilteredInMatch::Always;
  std::vector<int> after_restart;
  for (std::uint64_t seed = 1; seed <= kKidnapSeeds; ++seed) {
    const Kidnap k = kidnap(o, seed);
    INFO("seed " << seed << ", updates after the kidnap localized at a wrong pose: "
                 << Catch::Detail::stringify(k.localized_while_wrong));
    // The readings contradict the tracked pose at once...
    CHECK(k.contradicted);
    REQUIRE(k.relocalized > 0);
    // ...so relocalize_after updates in a row not localized should search around the last
    // good pose, and as many again, the search finding nothing there, restart global
    // localization; three more for slack each. A status that flickers back to localized at the
    // old pose (as an unsmoothed match did, restarting only at 28 to 29 without the search)
    // fails here.
    REQUIRE(k.searched > 0);
    CHECK(k.searched <= o.relocalize_after + 3);
    CHECK(k.relocalized > k.searched);
    CHECK(k.relocalized <= k.searched + o.relocalize_after + 3);
    // Without renewal nothing brings back a pose the cloud has lost: over seeds 1..16, two
    // runs had not found the new pose when the path ended, one of them localized at a wrong
    // pose in the bottom arm. Counted below rather than failed here.
    if (k.recovered < 0)
      continue;
    CHECK(k.recovered > k.relocalized);
    // Observed 1 to 27 updates from the restart to convergence over seeds 1..16.
    CHECK(k.recovered - k.relocalized <= 40);
    after_restart.push_back(k.recovered - k.relocalized);
    CHECK(k.last.localized);
    CHECK(correct(k.last, k.truth));
  }
  REQUIRE(after_restart.size() >= kKidnapSeeds - 1);
  // Observed a median of 5 over these seeds.
  std::sort(after_restart.begin(), after_restart.end());
  CHECK(after_restart[after_restart.size() / 2] <= 12);
}

TEST_CASE("localizer: a kidnap is recovered with the default renewal", "[localizer]") {
  // Renewed samples may find the new pose before relocalize_after updates have passed, without
  // a restart, so only the recovery is asserted.
  std::vector<int> recovered;
  LocalizerOptions o = local_options(kStartA, 1000);
  o.filtered_in_match = hycar::localizer::FilteredInMatch::Always;  // as the Table 1 runs
  for (std::uint64_t seed = 1; seed <= kKidnapSeeds; ++seed) {
    INFO("seed " << seed);
    const Kidnap k = kidnap(o, seed);
    CHECK(k.contradicted);
    REQUIRE(k.recovered > 0);
    // Observed the first correct localized estimate 3 to 50 updates after the kidnap over seeds
    // 1..16, the 50 after 27 updates localized at a wrong pose.
    CHECK(k.recovered <= 70);
    recovered.push_back(k.recovered);
    CHECK(k.last.localized);
    CHECK(correct(k.last, k.truth));
  }
  // Observed a median of 12 over these seeds.
  std::sort(recovered.begin(), recovered.end());
  CHECK(recovered[recovered.size() / 2] <= 25);
}

TEST_CASE(
    "localizer: a kidnap is still seen and recovered when the filter's readings count "
    "only when most",
    "[localizer]") {
  // The default: a kidnapped robot's readings mostly miss the map where it believes it is, and
  // those the filter keeps do not match either, so the pose is still found wrong.
  std::vector<int> recovered;
  for (std::uint64_t seed = 1; seed <= kKidnapSeeds; ++seed) {
    INFO("seed " << seed);
    const Kidnap k = kidnap(local_options(kStartA, 1000), seed);
    CHECK(k.contradicted);
    REQUIRE(k.recovered > 0);
    // Observed 3 to 15 updates for seeds 1..8 but seed 4's 75.
    CHECK(k.recovered <= 90);
    recovered.push_back(k.recovered);
    CHECK(k.last.localized);
    CHECK(correct(k.last, k.truth));
  }
  // Observed a median of 12, as with `always`.
  std::sort(recovered.begin(), recovered.end());
  CHECK(recovered[recovered.size() / 2] <= 25);
}

TEST_CASE("localizer: KLD sampling with the default resampling is rejected up front",
          "[localizer]") {
  // MRPT's KLD sampling draws multinomially: with the default (systematic) resampling the
  // combination would silently resample otherwise than configured, so the options refuse it.
  const Rig& r = rig();
  LocalizerOptions o = global_options(500);
  o.kld = true;  // resampling left at its default
  REQUIRE(o.resampling != hycar::localizer::Resampling::Multinomial);
  try {
    Localizer loc(o, SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 1);
    FAIL("kld = true with systematic resampling was accepted");
  } catch (const InputError& e) {
    CHECK(e.where().section == "localizer");
    CHECK(e.where().key == "resampling");
    CHECK_THAT(std::string(e.what()), Catch::Contains("multinomial"));
  }
  o.resampling = hycar::localizer::Resampling::Multinomial;
  CHECK_NOTHROW(Localizer(o, SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 1));
}

TEST_CASE("localizer: KLD sampling shrinks the cloud once localized", "[localizer]") {
  const Rig& r = rig();
  LocalizerOptions o = global_options(2000);
  o.kld = true;
  o.resampling =
      hycar::localizer::Resampling::Multinomial;  // what MRPT's adaptive sample size requires
  o.kld_min_particles = 200;
  o.kld_max_particles = 3000;
  Localizer loc(o, SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 1);
  TPose2D truth = kStartA;
  std::vector<int> counts;
  for (const Odometry& od : odometry_of(kPathA)) {
    truth = compose(truth, od);
    counts.push_back(loc.update(od, r.sim.read(truth)).particles);
    CHECK(counts.back() >= o.kld_min_particles);
    CHECK(counts.back() <= o.kld_max_particles);
  }
  REQUIRE(loc.state().localized);
  REQUIRE(correct(loc.state(), truth));
  // Observed (seed 1): 3000 particles on the first update, 200 to 212 from update 5 on.
  const int global = *std::max_element(counts.begin(), counts.begin() + 3);
  const int converged = *std::max_element(counts.end() - 20, counts.end());
  INFO("global " << global << ", converged " << converged);
  CHECK(converged < global / 2);
}

TEST_CASE("localizer: runs are reproducible from the seed alone", "[localizer]") {
  const auto ref = run_global(11);
  SECTION("same seed, same estimates") {
    CHECK(same(run_global(11), ref));
  }
  SECTION("another seed, other estimates") {
    CHECK_FALSE(same(run_global(12), ref));
  }
  SECTION("whatever the thread's generator holds") {
    mrpt::random::getRandomGenerator().randomize(999);
    CHECK(same(run_global(11), ref));
  }
  SECTION("two localizers interleaved in one thread") {
    const auto other = run_global(12);
    const Rig& r = rig();
    Localizer a(global_options(500), SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 11);
    Localizer b(global_options(500), SonarModelOptions{}, r.grid, hycar::test::sonar_ring(), 12);
    std::vector<TPose2D> ea, eb;
    TPose2D truth = kStartA;
    const auto odometry = odometry_of(kPathA);
    for (std::size_t i = 0; i < ref.size(); ++i) {
      truth = compose(truth, odometry[i]);
      const auto readings = r.sim.read(truth);
      ea.push_back(a.update(odometry[i], readings).estimate.pose);
      eb.push_back(b.update(odometry[i], readings).estimate.pose);
    }
    CHECK(same(ea, ref));
    CHECK(same(eb, other));
  }
  SECTION("the thread's generator is left as it was") {
    auto& thread_rng = mrpt::random::getRandomGenerator();
    thread_rng.randomize(1234);
    std::vector<std::uint32_t> expected;
    for (int i = 0; i < 8; ++i)
      expected.push_back(thread_rng.drawUniform32bit());
    thread_rng.randomize(1234);
    run_global(11, 5);
    std::vector<std::uint32_t> after;
    for (int i = 0; i < 8; ++i)
      after.push_back(thread_rng.drawUniform32bit());
    CHECK(after == expected);
  }
}

namespace {

// An 8 x 8 m hall, empty: in its middle, 1 m sonars read nothing in any direction.
struct Hall {
  hycar::maps::PolygonMap map = [] {
    hycar::maps::PolygonWithHoles p;
    p.outer = mrpt::math::TPolygon2D(
        std::vector<mrpt::math::TPoint2D>{{0.0, 0.0}, {8.0, 0.0}, {8.0, 8.0}, {0.0, 8.0}});
    return hycar::maps::PolygonMap({p});
  }();
  hycar::maps::GridMap grid = hycar::test::grid_of(map, 0.05, 0.05);
  RangeSimulator sim{map, hycar::test::sonar_ring()};
};

struct HallCrossing {
  int held = 0;            // updates that followed the odometry for want of evidence
  int restarts = 0;        // searches and global draws
  double final_error = 0;  // m, at the end, back beside a wall
  bool localized_at_end = false;
};

// From beside the south-west corner, 0.5 m from both walls, north-east through the middle of
// the hall and on to 0.5 m from the north-east corner: about 5 m with no wall within reach.
HallCrossing cross_hall(double min_evidence, std::uint64_t seed) {
  static const Hall hall;
  const TPose2D start{0.5, 0.5, 45 * kDeg};
  LocalizerOptions o = local_options(start, 500);
  o.min_evidence = min_evidence;
  o.cluster_radius = o.certainty_radius = o.grouped_radius = 0.1;
  o.localized_dispersion = 0.1;
  Localizer loc(o, SonarModelOptions{}, hall.grid, hycar::test::sonar_ring(), seed);
  HallCrossing out;
  TPose2D truth = start;
  for (const Odometry& od : odometry_of({{.forward = 9.9}}, 0.05)) {
    truth = compose(truth, od);
    const LocalizerState& s = loc.update(od, hall.sim.read(truth));
    out.held += s.held ? 1 : 0;
    out.restarts += (s.searching || s.relocalizing) ? 1 : 0;
  }
  out.final_error = distance_xy(loc.state().estimate.pose, truth);
  out.localized_at_end = loc.state().localized;
  return out;
}

}  // namespace

TEST_CASE("localizer: an open hall's empty readings neither confirm nor doubt a good pose",
          "[localizer]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    INFO("seed " << seed);
    const HallCrossing c = cross_hall(LocalizerOptions{}.min_evidence, seed);
    // The cloud spreads with the motion where nothing is in reach, and the pose is held...
    CHECK(c.held > 0);
    // ...not doubted: no search, no global draw...
    CHECK(c.restarts == 0);
    // ...and the walls of the far corner take it back.
    CHECK(c.localized_at_end);
    CHECK(c.final_error < 0.1);
  }
}

TEST_CASE("localizer: with min_evidence = 0 the open hall's spread cloud is doubted",
          "[localizer]") {
  // Every update counts: the spreading cloud fails the localized test in the middle of the
  // hall, and the pose is searched for and drawn again over the whole hall (seed 3 then ended
  // localized 7 m from the truth).
  const HallCrossing c = cross_hall(0.0, 1);
  CHECK(c.held == 0);
  CHECK(c.restarts > 0);
}
