#include <catch2/catch.hpp>

#include <stdexcept>

#include "hycar/experiment/binomial_interval.h"
#include "hycar/experiment/navigation_report.h"

using namespace hycar::experiment;
using Catch::Matchers::Contains;

TEST_CASE("Clopper-Pearson: the exact interval's known values", "[experiment]") {
  // 100 of 100: the one-sided bound (0.025)^(1/100).
  const RateInterval all = clopper_pearson(100, 100);
  CHECK(all.high == 1.0);
  CHECK(all.low == Approx(0.96378).margin(1e-4));
  const RateInterval none = clopper_pearson(0, 10);
  CHECK(none.low == 0.0);
  CHECK(none.high == Approx(0.30850).margin(1e-4));
  // 9 of 10 (a textbook case): 0.5550 to 0.9975.
  const RateInterval nine = clopper_pearson(9, 10);
  CHECK(nine.low == Approx(0.5550).margin(1e-4));
  CHECK(nine.high == Approx(0.99747).margin(1e-4));
  CHECK_THROWS_AS(clopper_pearson(3, 0), std::invalid_argument);
  CHECK_THROWS_AS(clopper_pearson(11, 10), std::invalid_argument);
  CHECK_THROWS_AS(clopper_pearson(5, 10, 1.0), std::invalid_argument);
}

TEST_CASE("navigation summary: success, contacts and the localizer over the cycles",
          "[experiment]") {
  std::map<std::string, std::vector<double>> values;
  values["nav_success"] = {1, 1, 0, 1};
  values["collisions"] = {0, 2, 1, 0};
  values["collisions_by_robot"] = {0, 1, 0, 0};
  // The error is weighted by each run's cycles: (1 * 100 + 3 * 300) / 400 = 2.5.
  values["loc_error_xy_cm"] = {1, 3, 1, 3};
  values["loc_cycles_after_found"] = {100, 300, 0, 0};
  values["loc_certainty"] = {1, 1, 1, 1};
  values["loc_dispersion_xy_cm"] = {1, 1, 1, 1};
  values["loc_grouped"] = {0.9, 0.9, 0.9, 0.9};
  values["nav_min_clearance_m"] = {0.05, 0.02, 0.0, 0.03};
  values["nav_replans"] = {1, 2, 3, 2};
  const NavigationSummary s = summarize_navigation(values);
  CHECK(s.runs == 4);
  CHECK(s.successes == 3);
  CHECK(s.success_low == Approx(clopper_pearson(3, 4).low));
  CHECK(s.collisions == 3);
  CHECK(s.collisions_by_robot == 1);
  CHECK(s.runs_with_collisions == 2);
  CHECK(s.error_cm == Approx(2.5));
  CHECK(s.min_clearance_cm == Approx(0.0));
  CHECK(s.replans == Approx(2.0));
  const std::string report = navigation_report("static", s);
  CHECK_THAT(report, Contains("# Navigation: static"));
  CHECK_THAT(report, Contains("| 4 | 3/4 (75.0 %"));
  CHECK_THAT(report, Contains("2.16 cm"));
}
