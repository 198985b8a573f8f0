#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "simrob3d/controller.h"
#include "simrob3d/controller_api.h"

namespace simrob3d {

// A controller shared library behind the C ABI of controller_api.h, loaded with dlopen. It owns
// both the library and the controller instance it creates: the destructor destroys the instance
// first, then closes the library whose code that needs.
class ControllerPlugin final : public Controller {
 public:
  // Loads `library` and resolves its entry points. Throws hycar::InputError naming the file when
  // it is missing, is not a loadable shared library, lacks an entry point, or speaks an ABI
  // version outside SR3_CONTROLLER_API_MIN_VERSION..SR3_CONTROLLER_API_VERSION.
  static std::unique_ptr<ControllerPlugin> load(const std::filesystem::path& library);

  ~ControllerPlugin() override;
  ControllerPlugin(ControllerPlugin&& other) noexcept;
  ControllerPlugin& operator=(ControllerPlugin&& other) noexcept;
  ControllerPlugin(const ControllerPlugin&) = delete;
  ControllerPlugin& operator=(const ControllerPlugin&) = delete;

  // Creates the controller instance; a second call replaces it with a fresh one. Throws
  // hycar::InputError naming the library when the controller refuses to start (most often
  // because of its parameters), with the controller's own reason when it gives one (version 2).
  void start(const SR3_RobotInfo& robot) override;
  // Throws ControllerError when the controller returns non-zero or a non-finite command, and
  // std::logic_error when called before start().
  SR3_Command step(const SR3_SensorFrame& frame) override;
  std::string name() const override { return path_.string(); }
  std::string telemetry_header() const override { return report(header_); }
  std::string telemetry() const override { return report(telemetry_); }
  std::string trace() const override { return report(trace_); }
  bool finished() const override {
    return finished_ != nullptr && instance_ != nullptr && finished_(instance_) != 0;
  }
  std::string drawing() const override { return report(drawing_); }

  // The ABI version the library speaks.
  uint32_t api_version() const { return version_; }
  // As given to load().
  const std::filesystem::path& path() const { return path_; }

 private:
  using VersionFn = uint32_t (*)();
  using CreateFn = void* (*)(const SR3_RobotInfo*);
  using CreateV2Fn = void* (*)(const SR3_RobotInfo*, char*, uint32_t);
  using StepFn = int (*)(void*, const SR3_SensorFrame*, SR3_Command*);
  using DestroyFn = void (*)(void*);
  using ReportFn = const char* (*)(void*);
  using FinishedFn = int32_t (*)(void*);

  ControllerPlugin(std::filesystem::path path, void* library, uint32_t version, CreateFn create,
                   CreateV2Fn create_v2, StepFn step, DestroyFn destroy);
  void release() noexcept;
  std::string report(ReportFn fn) const;

  std::filesystem::path path_;
  void* library_ = nullptr;         // dlopen handle
  uint32_t version_ = 0;            // the ABI version the library speaks
  CreateFn create_ = nullptr;       // version 1
  CreateV2Fn create_v2_ = nullptr;  // version 2
  StepFn step_ = nullptr;
  DestroyFn destroy_ = nullptr;
  void* instance_ = nullptr;  // what create returned
  // Version 3, each optional.
  ReportFn header_ = nullptr;
  ReportFn telemetry_ = nullptr;
  ReportFn trace_ = nullptr;
  FinishedFn finished_ = nullptr;  // version 4, optional
  ReportFn drawing_ = nullptr;     // version 5, optional
};

}  // namespace simrob3d
