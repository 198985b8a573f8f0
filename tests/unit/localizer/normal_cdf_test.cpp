#include "hycar/localizer/normal_cdf.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

using hycar::localizer::NormalCdf;

namespace {

double exact_cdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

}  // namespace

TEST_CASE("normal CDF table: within 5e-7 of erfc over and beyond its range", "[localizer]") {
  const NormalCdf& cdf = NormalCdf::table();
  double worst = 0;
  // An odd step, so that points fall between the knots as well as near them.
  for (double z = -9.0; z <= 9.0; z += 0.000731)
    worst = std::max(worst, std::abs(cdf(z) - exact_cdf(z)));
  CHECK(worst < 5e-7);
  // Interpolation, not a step function: the error is far below the 0.0039 knot spacing's.
  CHECK(worst > 0);
}

TEST_CASE("normal CDF table: exact at the ends, monotone, and NaN gives one half", "[localizer]") {
  const NormalCdf& cdf = NormalCdf::table();
  CHECK(cdf(-NormalCdf::kLimit) == 0.0);
  CHECK(cdf(NormalCdf::kLimit) == 1.0);
  CHECK(cdf(-std::numeric_limits<double>::infinity()) == 0.0);
  CHECK(cdf(std::numeric_limits<double>::infinity()) == 1.0);
  CHECK(cdf(std::numeric_limits<double>::quiet_NaN()) == 0.5);
  CHECK(cdf(0.0) == Approx(0.5).margin(1e-12));
  double previous = 0;
  int decreases = 0;
  for (double z = -8.5; z <= 8.5; z += 0.001) {
    const double v = cdf(z);
    decreases += v < previous ? 1 : 0;
    previous = v;
  }
  CHECK(decreases == 0);
}
