// The shell scripts CI and users run (tools/*.sh, .ci/run) are checked nowhere else before they
// run: a bad edit once left tools/fuzz.sh unparsable, and it was found only when a fuzzing run
// died at its end. bash -n parses a script without running it.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

TEST_CASE("test suite: every shell script of tools/ and .ci/run parses", "[suite]") {
  const std::filesystem::path root = HYCAR_SOURCE_DIR;
  std::vector<std::filesystem::path> scripts{root / ".ci" / "run"};
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root / "tools")) {
    if (entry.path().extension() == ".sh")
      scripts.push_back(entry.path());
  }
  CHECK(scripts.size() > 5);
  for (const auto& script : scripts) {
    INFO(script.string());
    CHECK(std::system(("bash -n '" + script.string() + "' 2>&1").c_str()) == 0);
  }
}
