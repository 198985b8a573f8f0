#pragma once

#include <filesystem>
#include <string>

// The directories the build hands the tests (target_compile_definitions in tests/CMakeLists.txt),
// defined once here for every test file: the test executables are unity builds, where the
// file-scope names of several test files meet in one translation unit.
namespace hycar::test {

inline const std::filesystem::path kSourceDir{HYCAR_SOURCE_DIR};
inline const std::filesystem::path kTestDataDir{HYCAR_TEST_DATA_DIR};
inline const std::filesystem::path kPluginDir{HYCAR_PLUGIN_DIR};
// The floor plans and the fuzzers' findings that the tests read.
inline const std::filesystem::path kTestPlansDir = kTestDataDir / "plans";
inline const std::filesystem::path kFuzzDataDir = kTestDataDir / "fuzz";

// Only where the target builds the command-line tools: hycar_thread_tests does not.
#ifdef HYCAR_TOOLS_DIR
inline const std::filesystem::path kToolsDir{HYCAR_TOOLS_DIR};
inline const std::filesystem::path kHycarExecutable = kToolsDir / "hycar";
#endif

// The head of most test scenarios: the paper's robot (config/defaults/paper-robot.ini) in the
// Trinity arena (maps/trinity.dxf), ending with a newline.
inline std::string paper_robot_in_trinity() {
  return "@include " + (kSourceDir / "config/defaults/paper-robot.ini").string() +
         "\n[world]\nmap = " + (kSourceDir / "maps/trinity.dxf").string() + "\n";
}

}  // namespace hycar::test
