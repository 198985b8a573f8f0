#pragma once

#include <memory>
#include <string>

#include "hycar/abi/abi_controller.h"
#include "simrob3d/controller.h"

namespace hycar::experiment {

// [controller] type = hycar: the HyCAR controller linked into the program. It goes through the
// same ABI conversion as libhycar_controller.so, so both give the same run for a seed.
class BuiltinHycarController final : public simrob3d::Controller {
 public:
  void start(const SR3_RobotInfo& robot) override;
  SR3_Command step(const SR3_SensorFrame& frame) override;
  std::string name() const override { return "hycar (built in)"; }
  std::string telemetry_header() const override;
  std::string telemetry() const override;
  std::string trace() const override;
  bool finished() const override { return impl_ && impl_->finished(); }
  std::string drawing() const override;

 private:
  std::unique_ptr<abi::AbiController> impl_;
};

}  // namespace hycar::experiment
