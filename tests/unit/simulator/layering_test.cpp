// The layers point one way (ARCHITECTURE.md): SimRob3D knows the world and the controller ABI,
// never HyCAR's brain, so that a real robot can replace it; and HyCAR's modules do not know the
// simulator, only the experiments above both do.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/config/program_sections.h"
#include "support/paths.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

using hycar::test::kSourceDir;

// "file:line: text" for every include under `dir` that matches `forbidden`.
std::vector<std::string> includes_matching(const fs::path& dir, const std::regex& forbidden) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp" && ext != ".c"))
      continue;
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (std::regex_search(line, forbidden))
        found.push_back(entry.path().string() + ":" + std::to_string(n) + ": " + line);
    }
  }
  return found;
}

// The shared libraries an ELF file names as NEEDED, as readelf prints them.
std::vector<std::string> needed_libraries(const fs::path& elf) {
  const std::string command = "readelf -d '" + elf.string() + "'";
  std::vector<std::string> found;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char line[512];
  const std::regex needed(R"(\(NEEDED\).*\[(.*)\])");
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::cmatch m;
    if (std::regex_search(line, m, needed))
      found.push_back(m[1]);
  }
  REQUIRE(pclose(pipe) == 0);
  return found;
}

bool names_display_library(const std::vector<std::string>& libraries) {
  // Not mrpt-opengl: MRPT's maps need it (their 3-D views), and it opens no window; a linker
  // without --as-needed (clang's) names it for every program that uses a map.
  const std::regex display(R"(mrpt-gui|nanogui|glfw|libGL|libEGL|libX11)");
  for (const auto& l : libraries) {
    if (std::regex_search(l, display))
      return true;
  }
  return false;
}

// Passes when `found` (what a check turned up) is empty, listing it otherwise.
void check_none(const std::vector<std::string>& found) {
  for (const auto& f : found)
    UNSCOPED_INFO(f);
  CHECK(found.empty());
}

}  // namespace

TEST_CASE("layering: the programs link no display library, the 3-D view library does",
          "[layering]") {
  for (const char* program : {"hycar", "hycar-dxf2grid", "hycar-dxf2topo", "hycar-dxf2model"}) {
    const auto libraries = needed_libraries(fs::path(HYCAR_TOOLS_DIR) / program);
    INFO(program);
    CHECK(!libraries.empty());
    CHECK(!names_display_library(libraries));
  }
  const auto view = needed_libraries(fs::path(HYCAR_PLUGIN_DIR) / "libsimrob3d_view.so");
  CHECK(names_display_library(view));
  // Nothing but the view library itself and the tests reaches the window or the scene.
  const std::regex window(R"(#\s*include\s*["<]simrob3d/(window|scene)/)");
  std::vector<std::string> found;
  for (const char* dir : {"app", "libhycar", "tools", "simulator/src", "simulator/include"}) {
    const auto more = includes_matching(kSourceDir / dir, window);
    found.insert(found.end(), more.begin(), more.end());
  }
  check_none(found);
}

TEST_CASE("layering: the map tools' list of section names is the hycar program's registry",
          "[layering]") {
  // The program prints a "## [name]" heading per section of its registry.
  const hycar::test::TempDir dir;
  const auto r = hycar::test::run_shell(
      hycar::test::shell_quote((fs::path(HYCAR_TOOLS_DIR) / "hycar").string()) +
          " config --reference",
      dir.file("reference.md"));
  REQUIRE(r.exit_code == 0);
  std::vector<std::string> registry;
  const std::regex heading(R"(^## \[(.*)\]$)");
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, heading))
      registry.push_back(m[1]);
  }
  CHECK(registry.size() > 10);
  CHECK(registry == hycar::config::program_section_names());
}

TEST_CASE("layering: the map tools link no simulator library (Box2D, assimp)", "[layering]") {
  const std::regex simulator(R"(box2d|assimp)");
  for (const char* tool : {"hycar-dxf2grid", "hycar-dxf2topo"}) {
    INFO(tool);
    const auto libraries = needed_libraries(fs::path(HYCAR_TOOLS_DIR) / tool);
    CHECK(!libraries.empty());
    for (const auto& l : libraries)
      CHECK(!std::regex_search(l, simulator));
  }
  // The converse, so that the check is seen to bite: the program that runs scenarios does.
  bool hycar_links_box2d = false;
  for (const auto& l : needed_libraries(fs::path(HYCAR_TOOLS_DIR) / "hycar"))
    hycar_links_box2d = hycar_links_box2d || std::regex_search(l, simulator);
  CHECK(hycar_links_box2d);
}

TEST_CASE(
    "layering: the simulator includes nothing of the localizer, experiments or control "
    "layers",
    "[layering]") {
  const std::regex brain(
      R"(#\s*include\s*["<]hycar/(localizer|experiment|deliberative|blackboard|vital|functional|controller|abi)/)");
  const auto found = includes_matching(kSourceDir / "simulator", brain);
  check_none(found);
}

TEST_CASE("layering: HyCAR's modules do not include the simulator", "[layering]") {
  const std::regex simulator(R"(#\s*include\s*["<]simrob3d/)");
  std::vector<std::string> found;
  for (const char* module : {"core", "config", "maps", "localizer", "deliberative", "blackboard",
                             "vital", "functional", "controller"}) {
    for (const char* part : {"include/hycar", "src"}) {
      const fs::path dir = kSourceDir / "libhycar" / part / module;
      if (!fs::exists(dir))
        continue;
      const auto more = includes_matching(dir, simulator);
      found.insert(found.end(), more.begin(), more.end());
    }
  }
  check_none(found);
}

TEST_CASE("layering: the ABI adapter and the plug-in read only the controller ABI of SimRob3D",
          "[layering]") {
  const std::regex other(R"(#\s*include\s*["<]simrob3d/(?!controller_api\.h))");
  std::vector<std::string> found;
  for (const fs::path& dir :
       {kSourceDir / "libhycar" / "include" / "hycar" / "abi",
        kSourceDir / "libhycar" / "src" / "abi", kSourceDir / "libhycar" / "plugin"}) {
    const auto more = includes_matching(dir, other);
    found.insert(found.end(), more.begin(), more.end());
  }
  check_none(found);
}

TEST_CASE("structure: no source file of the library, simulator, programs or tools over 500 lines",
          "[layering]") {
  // Files a reader can hold in mind: past 500 lines a file holds more than one concept.
  std::vector<std::string> long_files;
  for (const char* top : {"libhycar", "simulator", "app", "tools"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kSourceDir / top)) {
      const auto ext = entry.path().extension();
      if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp" && ext != ".c"))
        continue;
      std::ifstream in(entry.path());
      int lines = 0;
      for (std::string line; std::getline(in, line);)
        ++lines;
      if (lines > 500)
        long_files.push_back(entry.path().string() + ": " + std::to_string(lines) + " lines");
    }
  }
  check_none(long_files);
}
