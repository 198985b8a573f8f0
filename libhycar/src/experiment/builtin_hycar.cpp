#include "hycar/experiment/builtin_hycar.h"

#include <stdexcept>

namespace hycar::experiment {

void BuiltinHycarController::start(const SR3_RobotInfo& robot) {
  impl_ = std::make_unique<abi::AbiController>(robot);
}

SR3_Command BuiltinHycarController::step(const SR3_SensorFrame& frame) {
  if (!impl_)
    throw std::logic_error("built-in HyCAR controller stepped before start()");
  return impl_->step(frame);
}

std::string BuiltinHycarController::telemetry_header() const {
  return impl_ ? impl_->telemetry_header() : std::string();
}
std::string BuiltinHycarController::telemetry() const {
  return impl_ ? impl_->telemetry() : std::string();
}
std::string BuiltinHycarController::trace() const {
  return impl_ ? impl_->trace() : std::string();
}
std::string BuiltinHycarController::drawing() const {
  return impl_ ? impl_->drawing() : std::string();
}

}  // namespace hycar::experiment
