#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace hycar::test {

// A file's whole content, bytes as they are; empty when it cannot be read.
inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace hycar::test
