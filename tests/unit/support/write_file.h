#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace hycar::test {

// Writes `text` into `path` byte for byte, replacing what was there; the test fails when it
// cannot.
inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

}  // namespace hycar::test
