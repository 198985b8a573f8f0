#include "hycar/localizer/sonar_model.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "hycar/localizer/sonar_model_options.h"

using hycar::InputError;
using hycar::config::ConfigFile;
using hycar::localizer::SonarModel;
using hycar::localizer::SonarModelOptions;

namespace {

// The paper's sonar: 1 to 100 cm.
constexpr double kMin = 0.01;
constexpr double kMax = 1.0;

// Midpoint rule; the integrands are smooth apart from the jump at the expected range (p_short),
// which costs O(step) and stays far below the tolerances used.
double integrate(const std::function<double(double)>& f, double a, double b, int steps = 200000) {
  const double h = (b - a) / steps;
  double sum = 0;
  for (int i = 0; i < steps; ++i)
    sum += f(a + (i + 0.5) * h);
  return sum * h;
}

void require_rejects(const std::string& ini, const std::string& key) {
  try {
    const auto o = SonarModelOptions::schema().load(ConfigFile::from_text(ini));
    o.validate();
    FAIL("accepted: " << ini);
  } catch (const InputError& e) {
    CHECK(e.where().section == "sonar_model");
    CHECK(e.where().key == key);
    CHECK(std::string(e.what()).find(key) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("sonar model: defaults load and validate", "[localizer]") {
  const auto o = SonarModelOptions::schema().load(ConfigFile());
  CHECK(o.z_hit == 0.8);
  CHECK(o.z_short == 0.1);
  CHECK(o.z_max == 0.05);
  CHECK(o.z_rand == 0.05);
  CHECK(o.sigma_hit == 0.02);
  CHECK(o.sigma_hit_relative == 0.05);
  CHECK(o.lambda_short == 5.0);
  CHECK(o.max_range_tolerance == 0.005);
  CHECK(o.gamma == 0.99);
  CHECK(o.filter_when == hycar::localizer::FilterWhen::Localized);
  CHECK_NOTHROW(o.validate());
  const auto a = SonarModelOptions::schema().load(
      ConfigFile::from_text("[sonar_model]\nfilter_when = always\ngamma = 0.5\n"));
  CHECK(a.filter_when == hycar::localizer::FilterWhen::Always);
  CHECK(a.gamma == 0.5);
}

TEST_CASE("sonar model: bad options name their key", "[localizer]") {
  require_rejects("[sonar_model]\nz_short = -0.1\n", "z_short");
  require_rejects("[sonar_model]\nz_hit = 0\nz_short = 0\nz_max = 0\nz_rand = 0\n", "z_hit");
  require_rejects("[sonar_model]\ngamma = 0\n", "gamma");
  require_rejects("[sonar_model]\ngamma = 1\n", "gamma");
  require_rejects("[sonar_model]\ngamma = 1.5\n", "gamma");
  require_rejects("[sonar_model]\nsigma_hit = 0\nsigma_hit_relative = 0\n", "sigma_hit");
  require_rejects("[sonar_model]\nsigma_hit = -0.01\n", "sigma_hit");
  require_rejects("[sonar_model]\nlambda_short = 0\n", "lambda_short");
  require_rejects("[sonar_model]\nfilter_when = sometimes\n", "filter_when");

  SECTION("options built in code are checked by validate and the model") {
    SonarModelOptions o;
    o.z_rand = -1;
    CHECK_THROWS_AS(o.validate(), InputError);
    CHECK_THROWS_AS(SonarModel(o, kMin, kMax), InputError);
    o = {};
    o.gamma = 1.0;
    CHECK_THROWS_AS(o.validate(), InputError);
    // Only the relative part, and a zero minimum range: sigma is 0 at the shortest reading.
    o = {};
    o.sigma_hit = 0;
    CHECK_NOTHROW(o.validate());
    CHECK_THROWS_AS(SonarModel(o, 0.0, kMax), InputError);
    CHECK_NOTHROW(SonarModel(o, kMin, kMax));
  }
}

TEST_CASE("sonar model: likelihood peaks at the expected range", "[localizer]") {
  const SonarModel m(SonarModelOptions{}, kMin, kMax);
  for (double expected : {0.1, 0.5, 0.9}) {
    const double at = m.likelihood(expected, expected);
    for (double off : {0.005, 0.02, 0.05, 0.2}) {
      CHECK(m.likelihood(expected + off, expected) < at);
      CHECK(m.likelihood(expected - off, expected) < at);
    }
  }
}

TEST_CASE("sonar model: continuous part and max mass integrate to one", "[localizer]") {
  // Precisely: the integral over [min, max] of (z_hit p_hit + z_short p_short + z_rand p_rand) /
  // sum(z), plus z_max / sum(z) for the max-range point mass, equals 1 within 1e-4. The continuous
  // part is likelihood() minus the point mass it adds to the max readings.
  SonarModelOptions o;
  o.z_max = 0.2;  // make a missing or doubled point mass stand out
  const SonarModel m(o, kMin, kMax);
  const double sum = o.z_hit + o.z_short + o.z_max + o.z_rand;
  const double max_mass = o.z_max / sum;
  for (double expected : {0.05, 0.3, 0.7, 0.99}) {
    const auto continuous = [&](double r) {
      return m.likelihood(r, expected) - (m.is_max_reading(r) ? max_mass : 0.0);
    };
    INFO("expected " << expected);
    CHECK(integrate(continuous, kMin, kMax) + max_mass == Approx(1.0).margin(1e-4));
    // Each part on its own is a density over the sensor's interval.
    CHECK(integrate([&](double r) { return m.p_hit(r, expected); }, kMin, kMax) ==
          Approx(1.0).margin(1e-4));
    CHECK(integrate([&](double r) { return m.p_short(r, expected); }, kMin, kMax) ==
          Approx(1.0).margin(1e-4));
  }
}

TEST_CASE("sonar model: short readings are likelier than long ones", "[localizer]") {
  const SonarModel m(SonarModelOptions{}, kMin, kMax);
  for (double off : {0.02, 0.05, 0.1, 0.3})
    CHECK(m.likelihood(0.5 - off, 0.5) > m.likelihood(0.5 + off, 0.5));

  SonarModelOptions no_short;
  no_short.z_short = 0;
  no_short.sigma_hit_relative = 0;  // a symmetric hit Gaussian
  const SonarModel symmetric(no_short, kMin, kMax);
  CHECK(symmetric.likelihood(0.4, 0.5) == Approx(symmetric.likelihood(0.6, 0.5)));
}

TEST_CASE("sonar model: max readings get the z_max mass", "[localizer]") {
  const SonarModelOptions o;
  const SonarModel m(o, kMin, kMax);
  const double sum = o.z_hit + o.z_short + o.z_max + o.z_rand;
  // Expected far from max: only the random floor is left off the point mass.
  const double expected = 0.3;
  const double floor = o.z_rand * m.p_rand() / sum;
  CHECK(m.likelihood(kMax, expected) == Approx(o.z_max / sum + floor).epsilon(1e-9));
  CHECK(m.likelihood(kMax - o.max_range_tolerance / 2, expected) ==
        Approx(o.z_max / sum + floor).epsilon(1e-9));
  CHECK(m.likelihood(kMax - 2 * o.max_range_tolerance, expected) == Approx(floor).epsilon(1e-9));
  // Beyond the sensor's limit reads as a max reading.
  CHECK(m.likelihood(kMax + 0.5, expected) == Approx(m.likelihood(kMax, expected)));
  CHECK(m.is_max_reading(kMax));
  CHECK_FALSE(m.is_max_reading(kMax - 2 * o.max_range_tolerance));
}

TEST_CASE("sonar model: log likelihood and probability of being shorter", "[localizer]") {
  const SonarModel m(SonarModelOptions{}, kMin, kMax);
  CHECK(m.log_likelihood(0.45, 0.5) == Approx(std::log(m.likelihood(0.45, 0.5))));
  CHECK(m.prob_shorter(0.5, 0.5) == Approx(0.5));
  const double sigma = SonarModelOptions{}.sigma(0.5);
  // One sigma short: 1 - Phi(-1) = Phi(1).
  CHECK(m.prob_shorter(0.5 - sigma, 0.5) == Approx(0.841344746).epsilon(1e-6));
  CHECK(m.prob_shorter(0.5 + sigma, 0.5) == Approx(0.158655254).epsilon(1e-6));
  CHECK(m.prob_shorter(0.1, 0.5) > 0.999999);
  CHECK(m.prob_shorter(0.9, 0.5) < 1e-6);
}
