#include "hycar/localizer/distance_filter.h"

#include <catch2/catch.hpp>

#include <random>
#include <stdexcept>
#include <vector>

#include "hycar/localizer/sonar_model.h"
#include "hycar/localizer/sonar_model_options.h"

using hycar::localizer::distance_filter;
using hycar::localizer::FilterDecision;
using hycar::localizer::SonarModel;
using hycar::localizer::SonarModelOptions;

namespace {

constexpr double kMinRange = 0.01;
constexpr double kMaxRange = 1.0;

// `count` particles around one pose: each sees the pose's ranges give or take a few millimetres,
// as a tight cloud does. Max-range ranges stay at max range.
std::vector<std::vector<double>> cluster(const std::vector<double>& ranges, int count,
                                         unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0.0, 0.003);
  std::vector<std::vector<double>> out;
  for (int k = 0; k < count; ++k) {
    std::vector<double> row;
    for (double r : ranges)
      row.push_back(r >= kMaxRange ? kMaxRange : r + jitter(rng));
    out.push_back(row);
  }
  return out;
}

}  // namespace

TEST_CASE("distance filter: an unmapped box is filtered, the rest kept", "[localizer]") {
  const SonarModel model(SonarModelOptions{}, kMinRange, kMaxRange);
  // Sensor 0 looks at a wall at 0.5 m with an unmapped box in front at 0.15 m; sensors 1 and 2
  // see what the map says; sensor 3 sees nothing within range.
  const std::vector<double> truth{0.5, 0.3, 0.8, kMaxRange};
  const std::vector<double> readings{0.15, 0.302, 0.795, kMaxRange};
  const auto expected = cluster(truth, 100, 1);
  const std::vector<double> weights(100, 1.0);

  const FilterDecision d = distance_filter(readings, expected, weights, model, 0.99);
  REQUIRE(d.keep.size() == 4);
  REQUIRE(d.p_short.size() == 4);
  CHECK_FALSE(d.keep[0]);
  CHECK(d.p_short[0] > 0.99);
  CHECK(d.keep[1]);
  CHECK(d.p_short[1] < 0.9);
  CHECK(d.keep[2]);
  CHECK(d.p_short[2] < 0.9);
  CHECK(d.keep[3]);
  CHECK(d.p_short[3] == 0.0);
}

TEST_CASE("distance filter: a max reading is kept even where the map expects an obstacle",
          "[localizer]") {
  const SonarModel model(SonarModelOptions{}, kMinRange, kMaxRange);
  const auto expected = cluster({0.2}, 20, 2);
  const FilterDecision d =
      distance_filter({kMaxRange - 0.001}, expected, std::vector<double>(20, 1.0), model, 0.99);
  CHECK(d.keep[0]);
  CHECK(d.p_short[0] == 0.0);
}

TEST_CASE("distance filter: the decision follows the cluster holding the weight", "[localizer]") {
  const SonarModel model(SonarModelOptions{}, kMinRange, kMaxRange);
  // Cluster A expects 0.5 m on the sensor, cluster B 0.15 m; the reading is 0.15 m.
  auto expected = cluster({0.5}, 50, 3);
  const auto b = cluster({0.15}, 50, 4);
  expected.insert(expected.end(), b.begin(), b.end());
  const std::vector<double> readings{0.15};

  std::vector<double> on_a(100, 1e-6), on_b(100, 1e-6);
  for (int k = 0; k < 50; ++k) {
    on_a[k] = 1.0;
    on_b[50 + k] = 1.0;
  }
  const FilterDecision a = distance_filter(readings, expected, on_a, model, 0.99);
  CHECK_FALSE(a.keep[0]);
  CHECK(a.p_short[0] > 0.99);
  const FilterDecision bd = distance_filter(readings, expected, on_b, model, 0.99);
  CHECK(bd.keep[0]);
  CHECK(bd.p_short[0] < 0.9);

  SECTION("weights need not be normalised") {
    std::vector<double> scaled = on_a;
    for (double& w : scaled)
      w *= 37.0;
    CHECK(distance_filter(readings, expected, scaled, model, 0.99).p_short[0] ==
          Approx(a.p_short[0]));
  }
}

TEST_CASE("distance filter: gamma closer to 1 filters less", "[localizer]") {
  const SonarModel model(SonarModelOptions{}, kMinRange, kMaxRange);
  // One sensor expecting 0.5 m, readings from far too short to on target.
  std::vector<double> readings;
  for (double r = 0.30; r <= 0.50; r += 0.005)
    readings.push_back(r);
  std::vector<std::vector<double>> expected(30, std::vector<double>(readings.size(), 0.5));
  const std::vector<double> weights(30, 1.0);

  auto filtered = [&](double gamma) {
    const FilterDecision d = distance_filter(readings, expected, weights, model, gamma);
    int n = 0;
    for (bool keep : d.keep)
      n += keep ? 0 : 1;
    return n;
  };
  const int at_50 = filtered(0.5);
  const int at_90 = filtered(0.9);
  const int at_99 = filtered(0.99);
  const int at_999 = filtered(0.999);
  CHECK(at_50 >= at_90);
  CHECK(at_90 >= at_99);
  CHECK(at_99 >= at_999);
  CHECK(at_50 > at_999);
  CHECK(at_999 > 0);
}

TEST_CASE("distance filter: inconsistent inputs are rejected", "[localizer]") {
  const SonarModel model(SonarModelOptions{}, kMinRange, kMaxRange);
  const std::vector<std::vector<double>> expected{{0.5, 0.5}, {0.5, 0.5}};
  CHECK_THROWS_AS(distance_filter({0.4}, expected, {1, 1}, model, 0.99), std::invalid_argument);
  CHECK_THROWS_AS(distance_filter({0.4, 0.4}, expected, {1}, model, 0.99), std::invalid_argument);
  CHECK_THROWS_AS(distance_filter({0.4, 0.4}, expected, {0, 0}, model, 0.99),
                  std::invalid_argument);
  CHECK_THROWS_AS(distance_filter({0.4, 0.4}, expected, {1, -1}, model, 0.99),
                  std::invalid_argument);
  CHECK_THROWS_AS(distance_filter({0.4, 0.4}, expected, {1, 1}, model, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(distance_filter({0.4, 0.4}, expected, {1, 1}, model, 0.0), std::invalid_argument);
}

TEST_CASE("distance filter: each reading is judged by its own sensor's model", "[localizer]") {
  // A sonar and a short-range infrared sensor side by side, as on a robot with both rings.
  const SonarModel sonar(SonarModelOptions{}, kMinRange, kMaxRange);
  SonarModelOptions ir_options;
  ir_options.sigma_hit = 0.002;
  ir_options.sigma_hit_relative = 0.01;
  const SonarModel ir(ir_options, 0.04, 0.3);
  const std::vector<double> readings{0.19, 0.19, 0.25, 0.3};
  const std::vector<const SonarModel*> models{&sonar, &ir, &sonar, &ir};
  const auto rows = cluster({0.21, 0.21, 0.6, 0.3}, 40, 5);
  std::vector<float> flat;
  for (const auto& row : rows)
    flat.insert(flat.end(), row.begin(), row.end());
  std::vector<double> weights(40);
  for (int k = 0; k < 40; ++k)
    weights[k] = 1.0 + 0.05 * k;

  const FilterDecision d =
      distance_filter(readings, flat.data(), weights.data(), rows.size(), models, 0.99);
  double weight_sum = 0;
  for (double w : weights)
    weight_sum += w;
  for (std::size_t i = 0; i < readings.size(); ++i) {
    INFO("reading " << i);
    if (models[i]->is_max_reading(readings[i])) {
      CHECK(d.p_short[i] == 0.0);
      continue;
    }
    double want = 0;
    for (std::size_t k = 0; k < rows.size(); ++k)
      want += weights[k] * models[i]->prob_shorter(readings[i], flat[k * readings.size() + i]);
    CHECK(d.p_short[i] == Approx(want / weight_sum).margin(1e-12));
  }
  // 2 cm short of 0.21 m is under one sonar sigma but about five infrared sigmas.
  CHECK(d.p_short[0] < 0.9);
  CHECK(d.p_short[1] > 0.99);
  CHECK_FALSE(d.keep[1]);
  CHECK_FALSE(d.keep[2]);
}
