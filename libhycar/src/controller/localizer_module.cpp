#include "hycar/controller/localizer_module.h"

#include "hycar/core/odometry.h"
#include "hycar/localizer/particle_subsample.h"

namespace hycar::controller {

LocalizerModule::LocalizerModule(const localizer::LocalizerOptions& options,
                                 const localizer::SonarModelOptions& sonar_model,
                                 const maps::GridMap& grid, const RobotModel& robot,
                                 std::uint64_t seed, bool drawn, Board& board)
    : out_(board.localizer.claim_writer()), drawn_(drawn) {
  for (std::size_t i = 0; i < robot.mounts.size(); ++i)
    mount_of_[{robot.mounts[i].sensor, robot.mounts[i].beam}] = static_cast<int>(i);
  localizer_ = std::make_unique<localizer::Localizer>(options, sonar_model, grid,
                                                      localizer::mounts_of(robot), seed);
}

void LocalizerModule::step(const SensorFrame& frame) {
  readings_.clear();
  for (const RangeReading& r : frame.readings) {
    const auto it = mount_of_.find({r.sensor, r.beam});
    if (it != mount_of_.end())
      readings_.push_back({it->second, r.range});
  }
  LocalizerSlot slot;
  slot.state = localizer_->update(frame.odometry, readings_);
  slot.readings = frame.readings;
  odometry_ = compose(odometry_, frame.odometry);
  slot.odometry = odometry_;
  if (drawn_)
    slot.particles =
        localizer::particle_subsample(localizer_->particles(), localizer::kDrawnParticles);
  out_.publish(std::move(slot), frame.cycle);
}

}  // namespace hycar::controller
