// libhycar_controller.so: the HyCAR controller as SimRob3D (or a real robot's host) loads it,
// behind the C ABI of controller_api.h. Nothing escapes the C boundary: a failure to start is
// reported through sr3_controller_create_v2's error text, a failure in a step as a non-zero
// return.
#include <cstdio>
#include <exception>

#include "hycar/abi/abi_controller.h"
#include "hycar/core/input_error.h"

namespace {

void say(char* error, uint32_t size, const char* text) {
  if (error != nullptr && size > 0)
    std::snprintf(error, size, "%s", text);
}

hycar::abi::AbiController* self(void* controller) {
  return static_cast<hycar::abi::AbiController*>(controller);
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) uint32_t sr3_controller_api_version(void) {
  return SR3_CONTROLLER_API_VERSION;
}

__attribute__((visibility("default"))) void* sr3_controller_create_v2(const SR3_RobotInfo* robot,
                                                                      char* error,
                                                                      uint32_t error_size) {
  try {
    return new hycar::abi::AbiController(*robot);
  } catch (const std::exception& e) {
    say(error, error_size, e.what());
  } catch (...) {
    say(error, error_size, "unknown failure while starting");
  }
  return nullptr;
}

__attribute__((visibility("default"))) int sr3_controller_step(void* controller,
                                                               const SR3_SensorFrame* frame,
                                                               SR3_Command* command) {
  try {
    *command = self(controller)->step(*frame);
    return 0;
  } catch (...) {
    return 1;
  }
}

__attribute__((visibility("default"))) void sr3_controller_destroy(void* controller) {
  delete self(controller);
}

__attribute__((visibility("default"))) const char* sr3_controller_telemetry_header(
    void* controller) {
  return self(controller)->telemetry_header().c_str();
}

__attribute__((visibility("default"))) const char* sr3_controller_telemetry(void* controller) {
  return self(controller)->telemetry().c_str();
}

__attribute__((visibility("default"))) const char* sr3_controller_trace(void* controller) {
  return self(controller)->trace().c_str();
}

__attribute__((visibility("default"))) int32_t sr3_controller_finished(void* controller) {
  return self(controller)->finished() ? 1 : 0;
}

// Only for the eye: a drawing that cannot be made is no reason to stop the run, it shows nothing.
__attribute__((visibility("default"))) const char* sr3_controller_drawing(void* controller) {
  try {
    return self(controller)->drawing().c_str();
  } catch (...) {
    return "";
  }
}

}  // extern "C"
