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

using hycar::InputError;
using hycar::localizer::Localizer;
using hycar::localizer::LocalizerOptions;
using hycar::localizer::LocalizerState;
using hycar::localizer::Odometry;
using hycar::localizer::SonarModelOptions;
using hycar::test::compose;
using hycar::test::correct;
using hycar::test::global_options;
using hycar::test::kDeg;
using hycar::test::kPathA;
using hycar::test::kPathB;
using hycar::test::kStartA;
using hycar::test::kStartB;
using hycar::test::local_options;
using hycar::test::odometry_of;
using hycar::test::Rig;
using hycar::test::rig;
using hycar::test::run_global;
using hycar::test::same;
using mrpt::math::TPose2D;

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
