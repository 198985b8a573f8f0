#include "hycar/localizer/localizer_options.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "hycar/localizer/localizer.h"
#include "hycar/localizer/sonar_model_options.h"
#include "support/sonar_robot.h"

using hycar::InputError;
using hycar::config::ConfigFile;
using hycar::localizer::Localizer;
using hycar::localizer::LocalizerOptions;
using hycar::localizer::SonarModelOptions;

namespace {

const hycar::maps::GridMap& grid() {
  static const hycar::maps::GridMap g = hycar::test::grid_of(hycar::test::l_room());
  return g;
}

// A valid starting point: the INI under test is appended to it, so each case breaks one thing.
const std::string kValid = "[localizer]\nparticles = 300\ninit = local\ninit_pose = 0.5 0.25 0\n";

void expect_rejected(const std::function<void()>& f, const std::string& section,
                     const std::string& key, const std::string& says = "") {
  try {
    f();
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.where().section == section);
    CHECK(e.where().key == key);
    CHECK_THAT(std::string(e.what()), Catch::Contains(key));
    if (!says.empty())
      CHECK_THAT(std::string(e.what()), Catch::Contains(says));
  }
}

// Loads and validates [localizer] from INI text, as the executables do.
void load_localizer(const std::string& ini) {
  LocalizerOptions::schema().load(ConfigFile::from_text(ini)).validate();
}

void rejects_ini(const std::string& ini, const std::string& key, const std::string& says = "") {
  INFO(ini);
  expect_rejected([&] { load_localizer(ini); }, "localizer", key, says);
}

// The same options through the Localizer's constructor, which must not trust its caller either.
void rejects_construction(const LocalizerOptions& o, const SonarModelOptions& m,
                          const std::string& section, const std::string& key,
                          const std::string& says = "") {
  expect_rejected([&] { Localizer(o, m, grid(), hycar::test::sonar_ring(), 1); }, section, key,
                  says);
}

LocalizerOptions valid() {
  return LocalizerOptions::schema().load(ConfigFile::from_text(kValid));
}

}  // namespace

TEST_CASE("localizer options: a valid section loads, validates and builds a localizer",
          "[localizer]") {
  const LocalizerOptions o = valid();
  CHECK_NOTHROW(o.validate());
  CHECK(o.particles == 300);
  const LocalizerOptions::Pose p = o.initial_pose();
  CHECK(p.x == 0.5);
  CHECK(p.y == 0.25);
  CHECK(p.theta == 0.0);
  CHECK(LocalizerOptions::schema()
            .load(ConfigFile::from_text("[localizer]\ninit_pose = -1.5 2 90\n"))
            .initial_pose()
            .theta == Approx(std::numbers::pi / 2));
  // Global initialisation needs no pose.
  CHECK_NOTHROW(load_localizer("[localizer]\ninit = global\n"));
  const Localizer loc(o, SonarModelOptions{}, grid(), hycar::test::sonar_ring(), 1);
  CHECK(loc.particles().size() == 300);
}

TEST_CASE("localizer options: particle counts outside [1, kMaxParticles]", "[localizer]") {
  rejects_ini(kValid + "particles = 0\n", "particles");
  rejects_ini(kValid + "particles = -5\n", "particles");
  rejects_ini(kValid + "particles = " + std::to_string(LocalizerOptions::kMaxParticles + 1) + "\n",
              "particles");
  CHECK_NOTHROW(load_localizer(
      kValid + "particles = " + std::to_string(LocalizerOptions::kMaxParticles) + "\n"));

  LocalizerOptions o = valid();
  o.particles = 0;
  expect_rejected([&] { o.validate(); }, "localizer", "particles");
  rejects_construction(o, {}, "localizer", "particles");
  o.particles = LocalizerOptions::kMaxParticles + 1;
  rejects_construction(o, {}, "localizer", "particles");
}

TEST_CASE("localizer options: sigmas must be positive", "[localizer]") {
  rejects_ini(kValid + "init_sigma_xy = 0\n", "init_sigma_xy");
  rejects_ini(kValid + "init_sigma_xy = -0.01\n", "init_sigma_xy");
  rejects_ini(kValid + "init_sigma_theta_deg = 0\n", "init_sigma_theta_deg");

  LocalizerOptions o = valid();
  o.init_sigma_xy = 0;
  rejects_construction(o, {}, "localizer", "init_sigma_xy");
  o = valid();
  o.init_sigma_xy = -0.02;
  rejects_construction(o, {}, "localizer", "init_sigma_xy");

  // The hit Gaussian needs a width somewhere.
  SonarModelOptions m;
  m.sigma_hit = 0;
  m.sigma_hit_relative = 0;
  rejects_construction(valid(), m, "sonar_model", "sigma_hit");
  m = {};
  m.sigma_hit = -0.01;
  rejects_construction(valid(), m, "sonar_model", "sigma_hit");
}

TEST_CASE("localizer options: the distance filter's gamma lies in (0, 1)", "[localizer]") {
  for (const double gamma : {0.0, 1.0, 1.5, -0.1}) {
    INFO("gamma " << gamma);
    SonarModelOptions m;
    m.gamma = gamma;
    rejects_construction(valid(), m, "sonar_model", "gamma");
  }
  SonarModelOptions m;
  m.gamma = 0.5;
  CHECK_NOTHROW(Localizer(valid(), m, grid(), hycar::test::sonar_ring(), 1));
}

TEST_CASE("localizer options: beam mixture weights that sum to zero", "[localizer]") {
  SonarModelOptions m;
  m.z_hit = m.z_short = m.z_max = m.z_rand = 0;
  rejects_construction(valid(), m, "sonar_model", "z_hit");
  expect_rejected(
      [] {
        SonarModelOptions::schema()
            .load(ConfigFile::from_text(
                "[sonar_model]\nz_hit = 0\nz_short = 0\nz_max = 0\nz_rand = 0\n"))
            .validate();
      },
      "sonar_model", "z_hit");
}

TEST_CASE("localizer options: the initial pose", "[localizer]") {
  SECTION("init = local needs one") {
    rejects_ini("[localizer]\ninit = local\n", "init_pose");
    LocalizerOptions o;
    o.init = hycar::localizer::InitMode::Local;
    o.init_pose = "";
    rejects_construction(o, {}, "localizer", "init_pose");
  }
  SECTION("three finite numbers, nothing else") {
    for (const std::string bad : {"0.5 0.25", "a b c", "0.5 0.25 0 1", "0.5,0.25,0", "0.5 0.25 x",
                                  "0.5 nan 0", "inf 0.25 0"}) {
      rejects_ini(kValid + "init_pose = " + bad + "\n", "init_pose", "init_pose");
      LocalizerOptions o = valid();
      o.init_pose = bad;
      INFO("init_pose '" << bad << "'");
      expect_rejected([&] { o.initial_pose(); }, "localizer", "init_pose");
    }
  }
  SECTION("outside the map") {
    for (const std::string outside : {"5 5 0", "-1 0.5 0", "0.5 3 90"}) {
      INFO("init_pose '" << outside << "'");
      LocalizerOptions o = valid();
      o.init_pose = outside;
      CHECK_NOTHROW(o.validate());  // the options alone cannot know
      rejects_construction(o, {}, "localizer", "init_pose", "outside the map");
    }
  }
  SECTION("inside a wall or obstacle") {
    LocalizerOptions o = valid();
    // The pillar's centre, then the outer wall's margin just beyond the room.
    for (const std::string wall : {"0.35 0.75 0", "1.2 0.52 0", "0.5 -0.02 0"}) {
      INFO("init_pose '" << wall << "'");
      o.init_pose = wall;
      rejects_construction(o, {}, "localizer", "init_pose", "obstacle or wall");
    }
  }
}

TEST_CASE("localizer options: KLD bounds out of order", "[localizer]") {
  // multinomial: the only resampling MRPT's adaptive sample size works with.
  rejects_ini(kValid +
                  "kld = true\nresampling = multinomial\nkld_min_particles = 500\n"
                  "kld_max_particles = 400\n",
              "kld_max_particles");
  LocalizerOptions o = valid();
  o.kld = true;
  o.resampling = hycar::localizer::Resampling::Multinomial;
  o.kld_min_particles = 500;
  o.kld_max_particles = 499;
  rejects_construction(o, {}, "localizer", "kld_max_particles");
  o.kld_max_particles = 500;
  CHECK_NOTHROW(o.validate());
}

TEST_CASE("localizer options: an unknown key names the nearest one", "[localizer]") {
  rejects_ini(kValid + "particle = 100\n", "particle", "did you mean 'particles'");
  rejects_ini(kValid + "relocalise_after = 5\n", "relocalise_after",
              "did you mean 'relocalize_after'");
  rejects_ini(kValid + "resample_es = 0.5\n", "resample_es", "did you mean 'resample_ess'");
}

TEST_CASE("localizer options: a typo of a key that extends a shorter key names the longer one",
          "[localizer]") {
  // [localizer] has keys that extend others (init -> init_pose, kld -> kld_min_particles): a
  // one-letter slip in the long key must not be answered with the short key it contains.
  rejects_ini(kValid + "init_pos = 0.5 0.25 0\n", "init_pos", "did you mean 'init_pose'");
  rejects_ini(kValid + "init_sigma_xyz = 0.1\n", "init_sigma_xyz", "did you mean 'init_sigma_xy'");
  rejects_ini(kValid + "kld_min_particle = 100\n", "kld_min_particle",
              "did you mean 'kld_min_particles'");
}
