#include "simrob3d/dl_error.h"

#include <dlfcn.h>

namespace simrob3d {

std::string dl_error_reason(const std::filesystem::path& library) {
  const char* raw = dlerror();
  std::string text = raw != nullptr ? raw : "unknown dlopen error";
  const std::string prefix = library.string() + ": ";
  if (text.starts_with(prefix))
    text.erase(0, prefix.size());
  if (const auto eol = text.find_first_of("\r\n"); eol != std::string::npos)
    text.resize(eol);
  return text;
}

}  // namespace simrob3d
