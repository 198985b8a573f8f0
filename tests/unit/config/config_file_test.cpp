#include "hycar/config/config_file.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "hycar/core/input_error.h"
#include "support/temp_dir.h"
#include "support/write_file.h"

namespace fs = std::filesystem;
using hycar::InputError;
using hycar::config::ConfigFile;
using hycar::test::TempDir;
using hycar::test::write_file;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

template <class F>
std::optional<InputError> input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("config: ConfigFile without a file has no sections and no values", "[config]") {
  const ConfigFile f;
  CHECK(f.sections().empty());
  CHECK(f.keys("grid").empty());
  CHECK_FALSE(f.value("grid", "resolution").has_value());
  CHECK_NOTHROW(f.check_sections({"grid"}));
}

TEST_CASE("config: ConfigFile::from_text lists sections, keys and trimmed values", "[config]") {
  const ConfigFile f = ConfigFile::from_text(
      "; a comment line\n"
      "# another\n"
      "[grid]\n"
      "resolution =   0.02   \n"
      "margin=0\n"
      "\n"
      "[topology]\n"
      "decomposition = rooms\n",
      "inline.ini");
  CHECK(f.name() == "inline.ini");
  const auto sections = f.sections();
  CHECK(sections.size() == 2);
  CHECK(std::count(sections.begin(), sections.end(), "grid") == 1);
  CHECK(std::count(sections.begin(), sections.end(), "topology") == 1);
  auto keys = f.keys("grid");
  std::sort(keys.begin(), keys.end());
  CHECK(keys == std::vector<std::string>{"margin", "resolution"});
  CHECK(f.value("grid", "resolution") == std::optional<std::string>("0.02"));
  CHECK(f.value("grid", "margin") == std::optional<std::string>("0"));
  CHECK(f.value("topology", "decomposition") == std::optional<std::string>("rooms"));
  CHECK_FALSE(f.value("grid", "decomposition").has_value());
  CHECK_FALSE(f.value("nowhere", "resolution").has_value());
}

TEST_CASE("config: ConfigFile::from_text without a name still names its source", "[config]") {
  const ConfigFile f = ConfigFile::from_text("[a]\nb = 1\n");
  CHECK_FALSE(f.name().empty());
  const auto e = input_error_of([&] { f.fail("a", "b", "bad"); });
  REQUIRE(e.has_value());
  CHECK_THAT(std::string(e->what()), Catch::StartsWith(f.name()));
}

TEST_CASE("config: where() gives the line of a section or key", "[config]") {
  const ConfigFile f = ConfigFile::from_text(
      "[dxf]\n"        // 1
      "units = mm\n"   // 2
      "\n"             // 3
      "[grid]\n"       // 4
      "; units = m\n"  // 5: a comment, not the key
      "units = m\n"    // 6: same key name, other section
      "margin = 1\n",  // 7
      "w.ini");
  CHECK(f.where("dxf").line == 1);
  CHECK(f.where("dxf", "units").line == 2);
  CHECK(f.where("grid").line == 4);
  CHECK(f.where("grid", "units").line == 6);
  CHECK(f.where("grid", "margin").line == 7);
  CHECK(f.where("grid", "absent").line == 0);
  CHECK(f.where("absent").line == 0);
  const auto w = f.where("grid", "margin");
  CHECK(w.file == "w.ini");
  CHECK(w.section == "grid");
  CHECK(w.key == "margin");
}

TEST_CASE("config: fail() throws one InputError line with file, line, section and key",
          "[config]") {
  const ConfigFile f = ConfigFile::from_text("[grid]\n\nresolution = 7\n", "f.ini");
  const auto e = input_error_of([&] { f.fail("grid", "resolution", "is too coarse"); });
  REQUIRE(e.has_value());
  CHECK(std::string(e->what()) == "f.ini:3: [grid] resolution: is too coarse");
  CHECK(e->problem() == "is too coarse");
  CHECK(e->where().line == 3);
}

// MRPT's CConfigFile keeps sections and keys in SimpleIni with case-insensitive comparison:
// lookups ignore case, sections spelt differently merge into one, the first spelling is the
// one listed, and a repeated key keeps its last value.
TEST_CASE("config: ConfigFile treats section and key names as MRPT does", "[config]") {
  const ConfigFile f = ConfigFile::from_text(
      "[Grid]\n"
      "Resolution = 0.5\n"
      "[GRID]\n"
      "margin = 2\n"
      "resolution = 0.7\n",
      "case.ini");
  SECTION("lookups ignore case") {
    CHECK(f.value("grid", "resolution") == std::optional<std::string>("0.7"));
    CHECK(f.value("GRID", "RESOLUTION") == std::optional<std::string>("0.7"));
    CHECK(f.value("grid", "MARGIN") == std::optional<std::string>("2"));
  }
  SECTION("differently cased sections are one") {
    const auto sections = f.sections();
    REQUIRE(sections.size() == 1);
    CHECK(lower(sections[0]) == "grid");
    auto keys = f.keys("grid");
    std::transform(keys.begin(), keys.end(), keys.begin(), lower);
    std::sort(keys.begin(), keys.end());
    CHECK(keys == std::vector<std::string>{"margin", "resolution"});
  }
  SECTION("check_sections accepts any case") {
    CHECK_NOTHROW(f.check_sections({"grid"}));
    CHECK_NOTHROW(ConfigFile::from_text("[grid]\n").check_sections({"GRID"}));
  }
  SECTION("where() finds names in any case") {
    CHECK(f.where("grid").line == 1);
    CHECK(f.where("grid", "MARGIN").line == 4);
  }
}

TEST_CASE("config: ConfigFile strips MRPT's end-of-line comments", "[config]") {
  const ConfigFile f = ConfigFile::from_text("[a]\nx = 1 // metres\nurl = http://x.org/y\n");
  CHECK(f.value("a", "x") == std::optional<std::string>("1"));
  // MRPT's exception to the // rule, for URLs.
  CHECK(f.value("a", "url") == std::optional<std::string>("http://x.org/y"));
}

TEST_CASE("config: MRPT's @define, variables and $eval work", "[config]") {
  const std::string text =
      "@define RES 0.25\n"
      "[grid]\n"
      "resolution = ${RES}\n"
      "margin = $eval{2*RES}\n";
  auto check = [](const ConfigFile& f) {
    REQUIRE(f.value("grid", "resolution").has_value());
    CHECK(std::stod(*f.value("grid", "resolution")) == 0.25);
    REQUIRE(f.value("grid", "margin").has_value());
    CHECK(std::stod(*f.value("grid", "margin")) == 0.5);
    // Lines are those of the file as written, not of the preprocessed text.
    CHECK(f.where("grid", "margin").line == 4);
  };
  SECTION("from text") {
    check(ConfigFile::from_text(text));
  }
  SECTION("from a file") {
    TempDir dir;
    write_file(dir.file("vars.ini"), text);
    check(ConfigFile::load(dir.file("vars.ini")));
  }
}

TEST_CASE("config: ConfigFile::load reads a file and names it", "[config]") {
  TempDir dir;
  const fs::path path = dir.file("maps.ini");
  write_file(path, "[grid]\nresolution = 0.05\n\nmargin = 0.1\n");
  const ConfigFile f = ConfigFile::load(path);
  CHECK(f.name() == path.string());
  CHECK(f.value("grid", "resolution") == std::optional<std::string>("0.05"));
  // CConfigFile, like the in-memory variant, ignores case.
  CHECK(f.value("GRID", "Resolution") == std::optional<std::string>("0.05"));
  CHECK(f.where("grid", "margin").line == 4);
  const auto e = input_error_of([&] { f.fail("grid", "margin", "x"); });
  REQUIRE(e.has_value());
  CHECK_THAT(std::string(e->what()), Catch::StartsWith(path.string() + ":4: [grid] margin"));
}

TEST_CASE("config: ConfigFile::load of an empty file has no sections", "[config]") {
  TempDir dir;
  write_file(dir.file("empty.ini"), "");
  CHECK(ConfigFile::load(dir.file("empty.ini")).sections().empty());
}

TEST_CASE("config: ConfigFile::load of a missing file is an InputError naming it", "[config]") {
  TempDir dir;
  const fs::path path = dir.file("absent.ini");
  const auto e = input_error_of([&] { (void)ConfigFile::load(path); });
  REQUIRE(e.has_value());
  CHECK(e->where().file == path.string());
  CHECK_THAT(std::string(e->what()), Catch::Contains(path.string()));
  // MRPT's CConfigFile would create it on destruction; a failed load must not.
  CHECK_FALSE(fs::exists(path));
}

TEST_CASE("config: ConfigFile::load of a directory is an InputError naming it", "[config]") {
  TempDir dir;
  const fs::path path = dir.file("conf.d");
  fs::create_directories(path);
  const auto e = input_error_of([&] { (void)ConfigFile::load(path); });
  REQUIRE(e.has_value());
  CHECK(e->where().file == path.string());
  CHECK_THAT(std::string(e->what()), Catch::Contains(path.string()));
}

TEST_CASE("config: ConfigFile::load does not write the file back", "[config]") {
  TempDir dir;
  const fs::path path = dir.file("keep.ini");
  const std::string text = "; keep me\n[grid]\nresolution   =   0.05 // note\n";
  write_file(path, text);
  { const ConfigFile f = ConfigFile::load(path); }
  std::ifstream in(path, std::ios::binary);
  const std::string after((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(after == text);
}

// MRPT 2.5's preprocessor has @define, ${...}, $eval{...}, $env{...} but no @include; ConfigFile
// adds it, so that scenarios can share defaults.
TEST_CASE("config: @include pulls another file in through ConfigFile::load", "[config]") {
  TempDir dir;
  write_file(dir.file("base.ini"), "[grid]\nresolution = 0.25\n");
  SECTION("relative to the including file") {
    write_file(dir.file("main.ini"), "@include base.ini\n[grid]\nmargin = 0.5\n");
    const ConfigFile f = ConfigFile::load(dir.file("main.ini"));
    CHECK(f.value("grid", "margin") == std::optional<std::string>("0.5"));
    CHECK(f.value("grid", "resolution") == std::optional<std::string>("0.25"));
  }
  SECTION("by absolute path") {
    write_file(dir.file("main.ini"),
               "@include " + dir.file("base.ini").string() + "\n[grid]\nmargin = 0.5\n");
    const ConfigFile f = ConfigFile::load(dir.file("main.ini"));
    CHECK(f.value("grid", "margin") == std::optional<std::string>("0.5"));
    CHECK(f.value("grid", "resolution") == std::optional<std::string>("0.25"));
  }
}

TEST_CASE("config: an @include of a device is refused at once, naming the line", "[config]") {
  // It was read until memory ran out: /dev/zero never ends.
  TempDir dir;
  write_file(dir.file("main.ini"), "[grid]\nmargin = 0.5\n@include /dev/zero\n");
  const auto e = input_error_of([&] { (void)ConfigFile::load(dir.file("main.ini")); });
  REQUIRE(e.has_value());
  CHECK(std::string(e->what()) ==
        dir.file("main.ini").string() +
            ":3: configuration file /dev/zero holds more than 16 MiB, more than any "
            "configuration (a device?)");
}

TEST_CASE("config: a preprocessing error is one InputError line naming the file", "[config]") {
  TempDir dir;
  const fs::path path = dir.file("vars.ini");
  write_file(path, "[grid]\nresolution = ${UNDEFINED}\n");
  const auto e = input_error_of([&] { (void)ConfigFile::load(path); });
  REQUIRE(e.has_value());
  const std::string msg = e->what();
  CHECK_THAT(msg, Catch::Contains(path.string()));
  CHECK_THAT(msg, Catch::Contains("UNDEFINED"));
  // MRPT's exception text carries a call-stack dump over many lines.
  CHECK(msg.find('\n') == std::string::npos);
}

TEST_CASE("config: check_sections names an unknown section and the nearest known one", "[config]") {
  const ConfigFile f = ConfigFile::from_text("[grid]\nresolution = 1\n\n[topolgy]\n", "s.ini");
  const auto e = input_error_of([&] { f.check_sections({"dxf", "grid", "topology"}); });
  REQUIRE(e.has_value());
  const std::string msg = e->what();
  CHECK_THAT(msg, Catch::StartsWith("s.ini:4: [topolgy]"));
  CHECK_THAT(msg, Catch::Contains("unknown section"));
  CHECK_THAT(msg, Catch::Contains("[topology]"));
  CHECK(e->where().section == "topolgy");
}

TEST_CASE("config: check_sections without a near name just says unknown", "[config]") {
  const ConfigFile f = ConfigFile::from_text("[zzzzzzzzzz]\n", "s.ini");
  const auto e = input_error_of([&] { f.check_sections({"dxf", "grid"}); });
  REQUIRE(e.has_value());
  CHECK_THAT(std::string(e->what()), Catch::Contains("[zzzzzzzzzz]"));
  CHECK_THAT(std::string(e->what()), !Catch::Contains("did you mean"));
}

// A key above the first section header lands in MRPT's unnamed section; the complaint must
// still name the key and its line.
TEST_CASE("config: a key before any section is named with its line", "[config]") {
  const ConfigFile f = ConfigFile::from_text("resolution = 1\n[grid]\n", "k.ini");
  const auto e = input_error_of([&] { f.check_sections({"grid"}); });
  REQUIRE(e.has_value());
  const std::string msg = e->what();
  INFO(msg);
  CHECK_THAT(msg, Catch::Contains("resolution"));
  CHECK_THAT(msg, Catch::StartsWith("k.ini:1:"));
}

// MRPT keeps the last of repeated keys, so the value complained about is on the last line.
TEST_CASE("config: a repeated key is located at the occurrence that counts", "[config]") {
  const ConfigFile f = ConfigFile::from_text("[grid]\nresolution = 0.1\nresolution = abc\n");
  REQUIRE(f.value("grid", "resolution") == std::optional<std::string>("abc"));
  CHECK(f.where("grid", "resolution").line == 3);
}

// SimpleIni accepts text after a section header's ']' (a comment, typically); keys under such a
// header keep their line numbers.
TEST_CASE("config: a section header with a trailing comment still gives key lines", "[config]") {
  const ConfigFile f = ConfigFile::from_text("[grid] ; lengths in m\nresolution = -1\n");
  REQUIRE(f.value("grid", "resolution") == std::optional<std::string>("-1"));
  CHECK(f.where("grid").line == 1);
  CHECK(f.where("grid", "resolution").line == 2);
}
