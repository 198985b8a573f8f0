#include "hycar/experiment/localization_score.h"

#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hycar::experiment {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// First index from which `flags` holds for at least `length` entries in a row, from `from` on;
// -1 when there is none.
long first_run(const std::vector<bool>& flags, std::size_t from, int length) {
  int streak = 0;
  for (std::size_t i = from; i < flags.size(); ++i) {
    streak = flags[i] ? streak + 1 : 0;
    if (streak >= length)
      return static_cast<long>(i) - length + 1;
  }
  return -1;
}

// The index of the first cycle numbered `cycle` or later; the size when there is none.
std::size_t index_of(const auto& cycles, int cycle) {
  std::size_t i = 0;
  while (i < cycles.size() && cycles[i].cycle < cycle)
    ++i;
  return i;
}

}  // namespace

void LocalizationScore::add_fault_metrics(std::map<std::string, double>& m) const {
  std::vector<bool> correct;
  for (const auto& c : cycles_)
    correct.push_back(c.correct);
  const auto max_error = [&](std::size_t from, std::size_t to) {
    double worst = 0;
    for (std::size_t i = from; i < to; ++i)
      worst = std::max(worst, cycles_[i].error_xy);
    return 100 * worst;
  };
  for (const FaultWindow& f : options_.faults) {
    const std::string key = "fault_" + f.name + "_";
    const std::size_t onset = index_of(cycles_, f.onset), end = index_of(cycles_, f.end);
    if (onset >= cycles_.size())
      continue;  // the run ended before the fault began
    m[key + "max_error_during_cm"] = max_error(onset, end);
    const auto doubt = std::find_if(cycles_.begin() + static_cast<long>(onset), cycles_.end(),
                                    [](const Cycle& c) { return !c.localized || c.relocalizing; });
    if (doubt != cycles_.end())
      m[key + "detect_cycles"] = doubt->cycle - f.onset;
    if (end >= cycles_.size())
      continue;  // still on when the run ended: nothing to recover from yet
    const long recovered = first_run(correct, end, options_.found_cycles);
    m[key + "recovered"] = recovered >= 0 ? 1.0 : 0.0;
    if (recovered < 0)
      continue;
    m[key + "recover_cycles"] = cycles_[static_cast<std::size_t>(recovered)].cycle - f.end;
    m[key + "max_error_after_cm"] = max_error(static_cast<std::size_t>(recovered), cycles_.size());
  }
}

void LocalizationScore::add(int cycle, const localizer::LocalizerState& state,
                            const mrpt::math::TPose2D& truth) {
  const auto& e = state.estimate;
  last_error_xy_ = std::hypot(e.pose.x - truth.x, e.pose.y - truth.y);
  last_error_theta_ = std::abs(mrpt::math::wrapToPi(e.pose.phi - truth.phi));
  last_correct_ =
      last_error_xy_ <= options_.correct_xy && last_error_theta_ <= options_.correct_heading;
  cycles_.push_back({cycle, last_error_xy_, last_error_theta_, e.certainty, e.dispersion_xy,
                     e.dispersion_theta, e.grouped, last_correct_, state.localized,
                     state.relocalizing});
}

std::map<std::string, double> LocalizationScore::metrics() const {
  std::map<std::string, double> m;
  std::vector<bool> correct;
  int correct_cycles = 0, localized_cycles = 0, relocalizations = 0;
  long detected = -1;
  for (std::size_t i = 0; i < cycles_.size(); ++i) {
    correct.push_back(cycles_[i].correct);
    correct_cycles += cycles_[i].correct ? 1 : 0;
    localized_cycles += cycles_[i].localized ? 1 : 0;
    if (cycles_[i].relocalizing) {
      ++relocalizations;
      if (detected < 0)
        detected = static_cast<long>(i);
    }
  }
  m["loc_correct_cycles"] = correct_cycles;
  m["loc_localized_cycles"] = localized_cycles;
  m["loc_relocalizations"] = relocalizations;
  const long found = first_run(correct, 0, options_.found_cycles);
  const bool converged = found >= 0 && !cycles_.empty() && cycles_.back().correct;
  m["loc_converged"] = converged ? 1.0 : 0.0;
  m["loc_found"] = found >= 0 ? 1.0 : 0.0;
  if (found >= 0) {
    m["loc_found_cycle"] = cycles_[static_cast<std::size_t>(found)].cycle;
    m["loc_cycles_after_found"] = static_cast<double>(cycles_.size()) - found;
    double exy = 0, eth = 0, cert = 0, dxy = 0, dth = 0, grp = 0;
    const auto n = static_cast<double>(cycles_.size() - static_cast<std::size_t>(found));
    for (std::size_t i = static_cast<std::size_t>(found); i < cycles_.size(); ++i) {
      exy += cycles_[i].error_xy;
      eth += cycles_[i].error_theta;
      cert += cycles_[i].certainty;
      dxy += cycles_[i].dispersion_xy;
      dth += cycles_[i].dispersion_theta;
      grp += cycles_[i].grouped;
    }
    m["loc_error_xy_cm"] = 100 * exy / n;
    m["loc_error_theta_deg"] = eth / n / kDeg;
    m["loc_certainty"] = cert / n;
    m["loc_dispersion_xy_cm"] = 100 * dxy / n;
    m["loc_dispersion_theta_deg"] = dth / n / kDeg;
    m["loc_grouped"] = grp / n;
  }
  add_fault_metrics(m);
  if (detected >= 0) {
    m["loc_detect_cycle"] = cycles_[static_cast<std::size_t>(detected)].cycle;
    const long recovered =
        first_run(correct, static_cast<std::size_t>(detected) + 1, options_.found_cycles);
    if (recovered >= 0)
      m["loc_recover_cycle"] = cycles_[static_cast<std::size_t>(recovered)].cycle;
  }
  return m;
}

}  // namespace hycar::experiment
