#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace hycar::test {

// The names in `dir`, sorted; none when it is not a directory.
inline std::set<std::string> entries_of(const std::filesystem::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    return names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.insert(e.path().filename().string());
  return names;
}

}  // namespace hycar::test
