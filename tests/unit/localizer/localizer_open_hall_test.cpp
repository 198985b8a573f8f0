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
using hycar::localizer::Odometry;
using hycar::localizer::SonarModelOptions;
using hycar::test::compose;
using hycar::test::distance_xy;
using hycar::test::kDeg;
using hycar::test::local_options;
using hycar::test::odometry_of;
using hycar::test::RangeSimulator;
using mrpt::math::TPose2D;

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
