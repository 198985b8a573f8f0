#pragma once

#include <filesystem>
#include <string>

namespace simrob3d {

// dlerror()'s reason for the last failed dlopen or dlsym of `library`, as one line without the
// path, which the message around it already names (dlerror repeats it and may span lines).
std::string dl_error_reason(const std::filesystem::path& library);

}  // namespace simrob3d
