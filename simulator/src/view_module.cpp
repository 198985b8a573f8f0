#include "simrob3d/view_module.h"

#include <dlfcn.h>

#include <mutex>

#include "simrob3d/dl_error.h"

namespace simrob3d {

namespace {

using VersionFn = int (*)();
using ModuleFn = const ViewModule* (*)();

// Loads the library and checks it; the handle stays open for the rest of the process, since the
// sinks and windows it made may live until exit.
const ViewModule& load(const hycar::InputLocation& asked_by) {
  const std::filesystem::path library = view_module_path();
  auto refuse = [&](const std::string& why) {
    return hycar::InputError(asked_by,
                             "needs the 3-D view library " + library.string() + ", " + why);
  };
  if (library.empty())
    throw refuse("which is found beside the program, whose own path /proc/self/exe does not tell");
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
    throw refuse("which does not load (" + dl_error_reason(library) + ")");
  auto version = reinterpret_cast<VersionFn>(dlsym(handle, "simrob3d_view_module_version"));
  auto module = reinterpret_cast<ModuleFn>(dlsym(handle, "simrob3d_view_module"));
  const int theirs = version != nullptr ? version() : -1;
  if (module == nullptr || theirs != kViewModuleVersion) {
    dlclose(handle);
    throw refuse(module == nullptr || version == nullptr
                     ? std::string("which lacks its entry points")
                     : "built for view interface " + std::to_string(theirs) + ", not " +
                           std::to_string(kViewModuleVersion) +
                           ": rebuild the program and the library together");
  }
  return *module();
}

}  // namespace

std::filesystem::path view_module_path() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec)
    return {};
  return exe.parent_path().parent_path() / "lib" / "libsimrob3d_view.so";
}

const ViewModule& view_module(const hycar::InputLocation& asked_by) {
  // Loaded once; a failure is not remembered, so every asker gets its own line.
  static std::mutex mutex;
  static const ViewModule* loaded = nullptr;
  const std::lock_guard lock(mutex);
  if (loaded == nullptr)
    loaded = &load(asked_by);
  return *loaded;
}

}  // namespace simrob3d
