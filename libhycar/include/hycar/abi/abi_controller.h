#pragma once

#include <memory>
#include <string>

#include "hycar/controller/hycar_controller.h"
#include "simrob3d/controller_api.h"

namespace hycar::abi {

// The HyCAR controller behind the ABI's structs: what libhycar_controller.so exports and what
// the hycar program builds in, one code path for both, so that the two give the same run.
class AbiController {
 public:
  // Reads the configuration the host hands over (ABI version 2's config text, version 3's file
  // for relative paths) and whether it will be drawn (version 5). Throws InputError for a
  // configuration it cannot run.
  explicit AbiController(const SR3_RobotInfo& robot);

  SR3_Command step(const SR3_SensorFrame& frame);
  const std::string& telemetry_header() const { return header_; }
  const std::string& telemetry() const { return telemetry_; }
  const std::string& trace() const { return brain_->trace(); }
  bool finished() const { return brain_->finished(); }
  // The last step's drawing as text (ABI version 5), made when asked; valid until the next call.
  const std::string& drawing();

 private:
  std::unique_ptr<controller::HycarController> brain_;
  std::string header_;
  std::string telemetry_;
  std::string drawing_;
};

}  // namespace hycar::abi
