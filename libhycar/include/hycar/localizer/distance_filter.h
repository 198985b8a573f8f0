#pragma once

#include <cstddef>
#include <vector>

#include "hycar/localizer/sonar_model.h"

namespace hycar::localizer {

// Per reading: whether it takes part in the weight update, and the probability that it is
// shorter than expected (that an unmapped obstacle caused it).
struct FilterDecision {
  std::vector<bool> keep;
  std::vector<double> p_short;
};

// Fox, Burgard, Thrun, "Markov localization for mobile robots in dynamic environments", JAIR 11
// (1999), the distance filter. For reading d_i the belief-weighted probability of being short
//
//     P_short(d_i) = sum_k w_k * P(d_i < o_{k,i} | l_k),
//
// where o_{k,i} is particle k's expected range for sensor i, w_k its normalised weight and
// P(d < o | l) = 1 - Phi((d - o) / sigma(o)) (SonarModel::prob_shorter). keep[i] is
// P_short(d_i) <= gamma. Max-range readings cannot be short: their p_short is 0 and they are kept.
//
// expected is [particle][sensor]; weights need not be normalised but must be >= 0 with a positive
// sum. Mismatched sizes, bad weights or gamma outside (0, 1) throw std::invalid_argument.
FilterDecision distance_filter(const std::vector<double>& readings,
                               const std::vector<std::vector<double>>& expected,
                               const std::vector<double>& weights, const SonarModel& model,
                               double gamma);

// The same on the particle filter's flat layout: expected[k * readings.size() + i], weights
// normalised or not, no size checks beyond the ones above.
FilterDecision distance_filter(const std::vector<double>& readings, const float* expected,
                               const double* weights, std::size_t particles,
                               const std::vector<const SonarModel*>& models, double gamma);

}  // namespace hycar::localizer
