#include "simrob3d/controller_plugin.h"

#include <dlfcn.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include "hycar/core/input_error.h"
#include "simrob3d/dl_error.h"

namespace simrob3d {
namespace {

[[noreturn]] void refuse(const std::filesystem::path& library, const std::string& reason) {
  throw hycar::InputError({.file = library.string()}, reason);
}

// Closes the library if load() gives up half-way.
struct LibraryCloser {
  void operator()(void* handle) const noexcept { dlclose(handle); }
};
using LibraryHandle = std::unique_ptr<void, LibraryCloser>;

void* lookup(void* library, const char* symbol) {
  dlerror();  // a null symbol value is legal, so only dlerror() tells failure apart
  void* address = dlsym(library, symbol);
  return dlerror() == nullptr ? address : nullptr;
}

template <class Fn>
Fn as_function(void* address) {
  return reinterpret_cast<Fn>(address);
}

std::string format_double(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::unique_ptr<ControllerPlugin> ControllerPlugin::load(const std::filesystem::path& library) {
  std::error_code ec;
  const auto status = std::filesystem::status(library, ec);
  if (!std::filesystem::exists(status))
    refuse(library, "controller library not found");
  if (std::filesystem::is_directory(status))
    refuse(library, "is a directory, not a controller library");

  // A name without a slash would make dlopen search the system library path instead of loading
  // the file the scenario names.
  const std::filesystem::path absolute = std::filesystem::absolute(library, ec);
  LibraryHandle handle(dlopen((ec ? library : absolute).c_str(), RTLD_NOW | RTLD_LOCAL));
  if (!handle)
    refuse(library, "not a loadable shared library (" + dl_error_reason(absolute) + ")");

  // The version first: a library built for another ABI may name or shape the others differently.
  void* version = lookup(handle.get(), "sr3_controller_api_version");
  if (version == nullptr)
    refuse(library, "missing entry point sr3_controller_api_version; not a SimRob3D controller");
  const uint32_t theirs = as_function<VersionFn>(version)();
  if (theirs < SR3_CONTROLLER_API_MIN_VERSION || theirs > SR3_CONTROLLER_API_VERSION) {
    refuse(library, "controller ABI version " + std::to_string(theirs) + ", but this host needs " +
                        std::to_string(SR3_CONTROLLER_API_MIN_VERSION) + " to " +
                        std::to_string(SR3_CONTROLLER_API_VERSION) + "; rebuild it against " +
                        "this controller_api.h");
  }

  const char* create_name = theirs >= 2 ? "sr3_controller_create_v2" : "sr3_controller_create";
  void* create = lookup(handle.get(), create_name);
  void* step = lookup(handle.get(), "sr3_controller_step");
  void* destroy = lookup(handle.get(), "sr3_controller_destroy");
  std::vector<std::string> missing;
  if (create == nullptr)
    missing.push_back(create_name);
  if (step == nullptr)
    missing.push_back("sr3_controller_step");
  if (destroy == nullptr)
    missing.push_back("sr3_controller_destroy");
  if (!missing.empty()) {
    std::string names;
    for (const auto& name : missing)
      names += (names.empty() ? "" : ", ") + name;
    refuse(library,
           (missing.size() == 1 ? "missing entry point " : "missing entry points ") + names);
  }

  const bool v2 = theirs >= 2;
  void* const loaded = handle.release();  // the plug-in owns it from here
  std::unique_ptr<ControllerPlugin> plugin(
      new ControllerPlugin(library, loaded, theirs, v2 ? nullptr : as_function<CreateFn>(create),
                           v2 ? as_function<CreateV2Fn>(create) : nullptr,
                           as_function<StepFn>(step), as_function<DestroyFn>(destroy)));
  if (theirs >= 3) {
    const auto optional = [&](const char* name) {
      void* fn = lookup(loaded, name);
      return fn == nullptr ? nullptr : as_function<ReportFn>(fn);
    };
    plugin->header_ = optional("sr3_controller_telemetry_header");
    plugin->telemetry_ = optional("sr3_controller_telemetry");
    plugin->trace_ = optional("sr3_controller_trace");
  }
  if (theirs >= 4) {
    if (void* fn = lookup(loaded, "sr3_controller_finished"))
      plugin->finished_ = as_function<FinishedFn>(fn);
  }
  if (theirs >= 5) {
    if (void* fn = lookup(loaded, "sr3_controller_drawing"))
      plugin->drawing_ = as_function<ReportFn>(fn);
  }
  return plugin;
}

std::string ControllerPlugin::report(ReportFn fn) const {
  if (fn == nullptr || instance_ == nullptr)
    return {};
  const char* text = fn(instance_);
  return text == nullptr ? std::string() : std::string(text);
}

ControllerPlugin::ControllerPlugin(std::filesystem::path path, void* library, uint32_t version,
                                   CreateFn create, CreateV2Fn create_v2, StepFn step,
                                   DestroyFn destroy)
    : path_(std::move(path)),
      library_(library),
      version_(version),
      create_(create),
      create_v2_(create_v2),
      step_(step),
      destroy_(destroy) {}

ControllerPlugin::~ControllerPlugin() {
  release();
}

ControllerPlugin::ControllerPlugin(ControllerPlugin&& other) noexcept
    : path_(std::move(other.path_)),
      library_(std::exchange(other.library_, nullptr)),
      version_(other.version_),
      create_(std::exchange(other.create_, nullptr)),
      create_v2_(std::exchange(other.create_v2_, nullptr)),
      step_(std::exchange(other.step_, nullptr)),
      destroy_(std::exchange(other.destroy_, nullptr)),
      instance_(std::exchange(other.instance_, nullptr)),
      header_(other.header_),
      telemetry_(other.telemetry_),
      trace_(other.trace_),
      finished_(other.finished_),
      drawing_(other.drawing_) {}

ControllerPlugin& ControllerPlugin::operator=(ControllerPlugin&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    library_ = std::exchange(other.library_, nullptr);
    version_ = other.version_;
    create_ = std::exchange(other.create_, nullptr);
    create_v2_ = std::exchange(other.create_v2_, nullptr);
    step_ = std::exchange(other.step_, nullptr);
    destroy_ = std::exchange(other.destroy_, nullptr);
    instance_ = std::exchange(other.instance_, nullptr);
    header_ = other.header_;
    telemetry_ = other.telemetry_;
    trace_ = other.trace_;
    finished_ = other.finished_;
    drawing_ = other.drawing_;
  }
  return *this;
}

void ControllerPlugin::release() noexcept {
  if (instance_ != nullptr)
    destroy_(std::exchange(instance_, nullptr));
  if (library_ != nullptr)
    dlclose(std::exchange(library_, nullptr));
}

void ControllerPlugin::start(const SR3_RobotInfo& robot) {
  if (library_ == nullptr)
    throw std::logic_error("controller plug-in started after it was moved from");
  if (instance_ != nullptr)
    destroy_(std::exchange(instance_, nullptr));
  // This loader is the host side of the ABI, so it states the version rather than trusting
  // every caller to fill it in.
  SR3_RobotInfo info = robot;
  info.api_version = SR3_CONTROLLER_API_VERSION;
  if (info.parameters == nullptr)
    info.parameters = "";
  if (info.config == nullptr)
    info.config = "";
  if (info.config_file == nullptr)
    info.config_file = "";
  if (create_v2_ != nullptr) {
    char reason[512] = {0};
    instance_ = create_v2_(&info, reason, sizeof reason);
    reason[sizeof reason - 1] = '\0';
    if (instance_ == nullptr) {
      std::string text = reason;
      if (const auto eol = text.find_first_of("\r\n"); eol != std::string::npos)
        text.resize(eol);
      refuse(path_, "controller refused to start: " +
                        (text.empty() ? std::string("it gave no reason") : text));
    }
    return;
  }
  instance_ = create_(&info);
  if (instance_ == nullptr) {
    refuse(path_,
           "controller refused to start (sr3_controller_create returned NULL); check "
           "its [controller] parameters and the robot it was given");
  }
}

SR3_Command ControllerPlugin::step(const SR3_SensorFrame& frame) {
  if (instance_ == nullptr)
    throw std::logic_error("controller " + name() + " stepped before start()");
  SR3_Command command{0.0, 0.0};
  const int result = step_(instance_, &frame, &command);
  if (result != 0)
    throw ControllerError(name(), frame.cycle, "returned " + std::to_string(result));
  if (!std::isfinite(command.speed) || !std::isfinite(command.turn)) {
    throw ControllerError(name(), frame.cycle,
                          "returned a non-finite command: speed " + format_double(command.speed) +
                              ", turn " + format_double(command.turn));
  }
  return command;
}

}  // namespace simrob3d
