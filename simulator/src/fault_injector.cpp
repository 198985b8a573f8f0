#include "simrob3d/fault_injector.h"

#include <algorithm>
#include <cmath>

namespace simrob3d {

FaultInjector::FaultInjector(std::vector<FaultSpec> faults,
                             const std::vector<RangeSensorSpec>& sensors, std::uint64_t seed)
    : faults_(std::move(faults)), sensors_(sensors), spikes_(seed) {
  for (const auto& f : faults_) {
    if (f.options.type == FaultType::DelayedFrames)
      history_length_ =
          std::max(history_length_, static_cast<std::size_t>(f.options.delay_cycles) + 1);
  }
}

const RangeSensorSpec* FaultInjector::sensor(int id) const {
  for (const auto& s : sensors_) {
    if (s.id == id)
      return &s;
  }
  return nullptr;
}

void FaultInjector::delay(int cycle, std::vector<SR3_Reading>& readings) {
  if (history_length_ == 0)
    return;
  history_.push_back(readings);
  if (history_.size() > history_length_)
    history_.pop_front();
  for (const auto& f : faults_) {
    if (f.options.type != FaultType::DelayedFrames || !f.active(cycle))
      continue;
    const auto late = static_cast<std::size_t>(f.options.delay_cycles);
    std::erase_if(readings, [&](const SR3_Reading& r) { return f.targets(r.sensor_id); });
    // Before the first delayed frame arrives, the target's readings are simply missing.
    if (history_.size() > late) {
      for (const SR3_Reading& r : history_[history_.size() - 1 - late]) {
        if (f.targets(r.sensor_id))
          readings.push_back(r);
      }
    }
    std::stable_sort(readings.begin(), readings.end(), [](const auto& a, const auto& b) {
      return a.sensor_id != b.sensor_id ? a.sensor_id < b.sensor_id : a.beam < b.beam;
    });
  }
}

void FaultInjector::readings(int cycle, std::vector<SR3_Reading>& readings) {
  delay(cycle, readings);
  for (const auto& f : faults_) {
    if (!f.active(cycle))
      continue;
    for (SR3_Reading& r : readings) {
      if (!f.targets(r.sensor_id))
        continue;
      const RangeSensorSpec* s = sensor(r.sensor_id);
      switch (f.options.type) {
        case FaultType::DeadSonar:
          r.range = s->max_range;
          break;
        case FaultType::StuckSonar:
          r.range = f.options.value;
          break;
        case FaultType::Spikes: {
          // Both draws every time, so that the sequence does not depend on the readings.
          std::uniform_real_distribution<double> chance(0.0, 1.0),
              range(s->min_range, s->max_range);
          const bool spike = chance(spikes_) < f.options.probability;
          const double spiked = range(spikes_);
          if (spike)
            r.range = spiked;
          break;
        }
        default:
          break;
      }
    }
  }
}

Motion FaultInjector::motion(int cycle, const Motion& motion) const {
  Motion out = motion;
  for (const auto& f : faults_) {
    if (!f.active(cycle))
      continue;
    if (f.options.type == FaultType::Slip)
      out = {out.dx * f.options.factor, out.dy * f.options.factor, out.dtheta * f.options.factor};
    if (f.options.type == FaultType::Spinning)
      out = {};
  }
  return out;
}

Motion FaultInjector::odometry(int cycle, const Motion& odometry) const {
  for (const auto& f : faults_) {
    if (f.active(cycle) && f.options.type == FaultType::EncoderDropout)
      return {};
  }
  return odometry;
}

std::optional<mrpt::math::TPose2D> FaultInjector::kidnap(int cycle) const {
  for (const auto& f : faults_) {
    if (f.options.type == FaultType::Kidnap && f.onset == cycle)
      return mrpt::math::TPose2D{f.options.x, f.options.y, f.options.theta_deg * M_PI / 180};
  }
  return std::nullopt;
}

}  // namespace simrob3d
