#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace hycar::test {

// A path in the system temp dir for a bench's scratch file `name`, apart for each process.
inline std::filesystem::path scratch(const char* name) {
  return std::filesystem::temp_directory_path() /
         ("hycar-bench-" + std::to_string(::getpid()) + "-" + name);
}

}  // namespace hycar::test
