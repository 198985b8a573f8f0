#include "hycar/config/section_schema.h"

#include <catch2/catch.hpp>

#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/config/range.h"
#include "hycar/core/input_error.h"

using hycar::InputError;
using hycar::config::ConfigFile;
using hycar::config::KeySpec;
using hycar::config::Range;
using hycar::config::SectionSchema;
using hycar::config::ValueType;

namespace {

// One key of every type and one of every Range form, so the schema machinery is exercised
// without depending on what the real modules happen to declare.
struct Probe {
  bool enabled = true;
  int count = 3;         // any
  int level = 5;         // between(1, 10)
  double gap = 0.5;      // above(0)
  double margin = 0.25;  // at_least(0)
  double ratio = 0.75;   // open(0, 1)
  double offset = -2.5;  // any
  std::string title = "probe";
  std::string mode = "fast";  // choice
  std::vector<std::string> items = {"a", "b*"};
  std::vector<std::string> extras = {};
};

const SectionSchema<Probe>& probe_schema() {
  static const SectionSchema<Probe> s{
      "probe",
      "Test-only section with one key of each type",
      {
          {"enabled", &Probe::enabled, "", {}, "a flag"},
          {"count", &Probe::count, "", Range::any(), "any integer"},
          {"level", &Probe::level, "", Range::between(1, 10), "integer in [1, 10]"},
          {"gap", &Probe::gap, "m", Range::above(0), "positive length"},
          {"margin", &Probe::margin, "m", Range::at_least(0), "non-negative length"},
          {"ratio", &Probe::ratio, "fraction", Range::open(0, 1), "strictly between 0 and 1"},
          {"offset", &Probe::offset, "m", Range::any(), "any real"},
          {"title", &Probe::title, "", {}, "free text"},
          {"mode", &Probe::mode, "", {}, "speed", {"fast", "slow"}},
          {"items", &Probe::items, "", {}, "patterns"},
          {"extras", &Probe::extras, "", {}, "more patterns, none by default"},
      }};
  return s;
}

Probe load_probe(const std::string& text) {
  return probe_schema().load(ConfigFile::from_text(text, "probe.ini"));
}

// The InputError loading `text` throws, or nothing when it loads (which the caller then fails).
std::optional<InputError> load_error(const std::string& text) {
  try {
    (void)load_probe(text);
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

// Every complaint about a value must let the user find it: file, section, key, line and value.
void check_names_value(const std::string& text, const std::string& key, int line,
                       const std::string& value) {
  INFO("input:\n" << text);
  const auto e = load_error(text);
  REQUIRE(e.has_value());
  const std::string msg = e->what();
  INFO("message: " << msg);
  CHECK_THAT(msg, Catch::StartsWith("probe.ini:" + std::to_string(line) + ":"));
  CHECK_THAT(msg, Catch::Contains("[probe]"));
  CHECK_THAT(msg, Catch::Contains(key));
  CHECK_THAT(msg, Catch::Contains(value));
  CHECK(e->where().file == "probe.ini");
  CHECK(e->where().section == "probe");
  CHECK(e->where().key == key);
  CHECK(e->where().line == line);
}

void check_accepts(const std::string& key, const std::string& value) {
  INFO(key << " = " << value);
  CHECK_NOTHROW(load_probe("[probe]\n" + key + " = " + value + "\n"));
}

void check_rejects(const std::string& key, const std::string& value) {
  check_names_value("[probe]\n" + key + " = " + value + "\n", key, 2, value);
}

}  // namespace

TEST_CASE("config: defaults come from the options struct", "[config]") {
  const Probe defaults{};
  SECTION("a file without the section") {
    const Probe p = load_probe("[other]\nx = 1\n");
    CHECK(p.enabled == defaults.enabled);
    CHECK(p.count == defaults.count);
    CHECK(p.gap == defaults.gap);
    CHECK(p.title == defaults.title);
    CHECK(p.mode == defaults.mode);
    CHECK(p.items == defaults.items);
    CHECK(p.extras.empty());
  }
  SECTION("no file at all") {
    const Probe p = probe_schema().load(ConfigFile());
    CHECK(p.level == defaults.level);
    CHECK(p.ratio == defaults.ratio);
    CHECK(p.items == defaults.items);
  }
  SECTION("keys the file leaves out keep theirs while the others change") {
    const Probe p = load_probe("[probe]\ncount = 42\n");
    CHECK(p.count == 42);
    CHECK(p.level == defaults.level);
    CHECK(p.offset == defaults.offset);
  }
  SECTION("the specs report the struct's initialisers as defaults") {
    const std::vector<KeySpec> specs = probe_schema().keys();
    REQUIRE(specs.size() == 11);
    CHECK(specs[0].default_text == "true");
    CHECK(specs[1].default_text == "3");
    CHECK(specs[3].default_text == "0.5");
    CHECK(specs[6].default_text == "-2.5");
    CHECK(specs[7].default_text == "probe");
    CHECK(specs[8].default_text == "fast");
    CHECK(specs[9].default_text == "a,b*");
    CHECK(specs[10].default_text == "");
  }
}

TEST_CASE("config: key specs carry type, unit, range and choices", "[config]") {
  const std::vector<KeySpec> specs = probe_schema().keys();
  REQUIRE(specs.size() == 11);
  CHECK(specs[0].type == ValueType::Bool);
  CHECK(specs[1].type == ValueType::Int);
  CHECK(specs[3].type == ValueType::Double);
  CHECK(specs[7].type == ValueType::String);
  CHECK(specs[8].type == ValueType::Choice);
  CHECK(specs[9].type == ValueType::List);
  CHECK(specs[3].unit == "m");
  CHECK(specs[5].unit == "fraction");
  CHECK(specs[2].range.describe() == "[1, 10]");
  CHECK(specs[8].choices == std::vector<std::string>{"fast", "slow"});
  CHECK(specs[4].description == "non-negative length");
  CHECK(probe_schema().section() == "probe");
  CHECK(probe_schema().description() == "Test-only section with one key of each type");
}

TEST_CASE("config: every key type loads", "[config]") {
  const Probe p = load_probe(
      "[probe]\n"
      "enabled = false\n"
      "count = -7\n"
      "level = 10\n"
      "gap = 1e-3\n"
      "margin = 0\n"
      "ratio = 0.125\n"
      "offset = -1000.5\n"
      "title =   two words  \n"
      "mode = slow\n"
      "items = WALL*, A-WALL* ,x\n"
      "extras = one\n");
  CHECK_FALSE(p.enabled);
  CHECK(p.count == -7);
  CHECK(p.level == 10);
  CHECK(p.gap == 1e-3);
  CHECK(p.margin == 0);
  CHECK(p.ratio == 0.125);
  CHECK(p.offset == -1000.5);
  CHECK(p.title == "two words");
  CHECK(p.mode == "slow");
  CHECK(p.items == std::vector<std::string>{"WALL*", "A-WALL*", "x"});
  CHECK(p.extras == std::vector<std::string>{"one"});
}

TEST_CASE("config: booleans take the usual spellings in any case", "[config]") {
  for (const std::string t : {"true", "yes", "on", "1", "TRUE", "Yes"}) {
    INFO(t);
    CHECK(load_probe("[probe]\nenabled = " + t + "\n").enabled);
  }
  for (const std::string f : {"false", "no", "off", "0", "False", "OFF"}) {
    INFO(f);
    CHECK_FALSE(load_probe("[probe]\nenabled = " + f + "\n").enabled);
  }
}

TEST_CASE("config: choices match in any case and load as declared", "[config]") {
  CHECK(load_probe("[probe]\nmode = SLOW\n").mode == "slow");
  CHECK(load_probe("[probe]\nmode = Fast\n").mode == "fast");
}

TEST_CASE("config: lists split on commas and drop empty items", "[config]") {
  CHECK(load_probe("[probe]\nitems =\n").items.empty());
  CHECK(load_probe("[probe]\nitems = , ,\n").items.empty());
  CHECK(load_probe("[probe]\nitems = solo\n").items == std::vector<std::string>{"solo"});
  CHECK(load_probe("[probe]\nitems = a,,b\n").items == std::vector<std::string>{"a", "b"});
}

TEST_CASE("config: a value of the wrong type names file, section, key, line and value",
          "[config]") {
  SECTION("text for a real") {
    check_names_value("[probe]\ncount = 1\ngap = abc\n", "gap", 3, "abc");
  }
  SECTION("a fraction for an integer") {
    check_names_value("; comment\n[probe]\n\ncount = 1.5\n", "count", 4, "1.5");
  }
  SECTION("maybe for a boolean") {
    check_names_value("[probe]\nenabled = maybe\n", "enabled", 2, "maybe");
  }
  SECTION("text for an integer") {
    check_rejects("level", "five");
  }
  SECTION("a number with trailing junk") {
    check_rejects("gap", "0.5m");
  }
  SECTION("an integer beyond int") {
    check_rejects("count", "99999999999");
  }
  SECTION("not-a-number and infinity are not reals") {
    check_rejects("offset", "nan");
    check_rejects("offset", "inf");
  }
  SECTION("an empty value for a real") {
    const auto e = load_error("[probe]\ngap =\n");
    REQUIRE(e.has_value());
    CHECK(e->where().key == "gap");
    CHECK(e->where().line == 2);
  }
}

TEST_CASE("config: an unknown choice names the value and the allowed ones", "[config]") {
  check_names_value("[probe]\nmode = medium\n", "mode", 2, "medium");
  const auto e = load_error("[probe]\nmode = medium\n");
  REQUIRE(e.has_value());
  CHECK_THAT(std::string(e->what()), Catch::Contains("fast") && Catch::Contains("slow"));
}

TEST_CASE("config: Range::above excludes its bound", "[config]") {
  check_rejects("gap", "0");
  check_rejects("gap", "-0.5");
  check_accepts("gap", "1e-9");
  check_accepts("gap", "1e300");
}

TEST_CASE("config: Range::at_least includes its bound", "[config]") {
  check_accepts("margin", "0");
  check_accepts("margin", "12.5");
  check_rejects("margin", "-0.001");
}

TEST_CASE("config: Range::between includes both bounds", "[config]") {
  check_accepts("level", "1");
  check_accepts("level", "10");
  check_rejects("level", "0");
  check_rejects("level", "11");
}

TEST_CASE("config: Range::open excludes both bounds", "[config]") {
  check_accepts("ratio", "0.5");
  check_accepts("ratio", "0.999");
  check_rejects("ratio", "0");
  check_rejects("ratio", "1");
  check_rejects("ratio", "-0.5");
}

TEST_CASE("config: an out-of-range message states the allowed range", "[config]") {
  const auto e = load_error("[probe]\nratio = 1\n");
  REQUIRE(e.has_value());
  CHECK_THAT(std::string(e->what()), Catch::Contains("(0, 1)"));
}

TEST_CASE("config: Range contains and describes each form", "[config]") {
  CHECK(Range::any().describe() == "any");
  CHECK(Range::above(0).describe() == "> 0");
  CHECK(Range::at_least(0.5).describe() == ">= 0.5");
  CHECK(Range::between(1, 64).describe() == "[1, 64]");
  CHECK(Range::open(0, 1).describe() == "(0, 1)");
  CHECK(Range{.hi = 3, .hi_open = true}.describe() == "< 3");
  CHECK(Range{.hi = 3}.describe() == "<= 3");

  CHECK(Range::any().contains(-1e308));
  CHECK_FALSE(Range::any().contains(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(Range::above(0).contains(0));
  CHECK(Range::at_least(0).contains(0));
  CHECK(Range::between(1, 2).contains(2));
  CHECK_FALSE(Range::open(1, 2).contains(2));
  CHECK_FALSE(Range::open(1, 2).contains(1));
}

TEST_CASE("config: an unknown key names the nearest valid one", "[config]") {
  SECTION("a typo") {
    const auto e = load_error("[probe]\ncount = 1\ncuont = 2\n");
    REQUIRE(e.has_value());
    const std::string msg = e->what();
    CHECK_THAT(msg, Catch::Contains("did you mean 'count'"));
    CHECK_THAT(msg, Catch::StartsWith("probe.ini:3:"));
    CHECK(e->where().key == "cuont");
  }
  SECTION("nothing close: no suggestion, but still an error") {
    const auto e = load_error("[probe]\nzzzzzzzzzz = 2\n");
    REQUIRE(e.has_value());
    CHECK_THAT(std::string(e->what()), Catch::Contains("unknown key"));
    CHECK_THAT(std::string(e->what()), !Catch::Contains("did you mean"));
  }
  SECTION("keys of other sections are not checked by this schema") {
    CHECK_NOTHROW(load_probe("[elsewhere]\ncuont = 2\n"));
  }
}

// MRPT's CConfigFile (SimpleIni underneath) compares section and key names without regard to
// case, so the schema must both find and validate them that way.
TEST_CASE("config: keys and sections load in any case, as MRPT reads them", "[config]") {
  SECTION("upper-case section and keys") {
    const Probe p = load_probe("[PROBE]\nCOUNT = 9\nMode = slow\n");
    CHECK(p.count == 9);
    CHECK(p.mode == "slow");
  }
  SECTION("a bad value under an upper-case key is still located") {
    const auto e = load_error("[Probe]\nLEVEL = 0\n");
    REQUIRE(e.has_value());
    CHECK(e->where().line == 2);
    CHECK_THAT(std::string(e->what()), Catch::Contains("level"));
  }
  SECTION("a misspelt upper-case key is still caught") {
    const auto e = load_error("[PROBE]\nCUONT = 9\n");
    REQUIRE(e.has_value());
    CHECK_THAT(std::string(e->what()), Catch::Contains("did you mean 'count'"));
  }
  SECTION("sections differing only in case are one section") {
    const Probe p = load_probe("[Probe]\ncount = 4\n[probe]\nlevel = 6\n");
    CHECK(p.count == 4);
    CHECK(p.level == 6);
  }
}

TEST_CASE("config: write() output loads back to the same options", "[config]") {
  // Every value off its default, including ones that only round-trip with exact formatting.
  Probe p;
  p.enabled = false;
  p.count = -12;
  p.level = 1;
  p.gap = 0.1 + 0.2;
  p.margin = 1e-12;
  p.ratio = 1.0 / 3.0;
  p.offset = -123456.789;
  p.title = "a title";
  p.mode = "slow";
  p.items = {"X*", "?Y"};
  p.extras = {};
  std::ostringstream out;
  probe_schema().write(out, p);
  INFO("written:\n" << out.str());
  const Probe q = load_probe(out.str());
  CHECK(q.enabled == p.enabled);
  CHECK(q.count == p.count);
  CHECK(q.level == p.level);
  CHECK(q.gap == p.gap);
  CHECK(q.margin == p.margin);
  CHECK(q.ratio == p.ratio);
  CHECK(q.offset == p.offset);
  CHECK(q.title == p.title);
  CHECK(q.mode == p.mode);
  CHECK(q.items == p.items);
  CHECK(q.extras == p.extras);
}

TEST_CASE("config: write() puts every key of the section once", "[config]") {
  std::ostringstream out;
  probe_schema().write(out, Probe{});
  const std::string s = out.str();
  CHECK_THAT(s, Catch::StartsWith("[probe]\n"));
  for (const KeySpec& k : probe_schema().keys()) {
    INFO(k.name);
    const std::string line = "\n" + k.name + " = " + k.default_text;
    CHECK(s.find(line) != std::string::npos);
    CHECK(s.find(line) == s.rfind("\n" + k.name + " = "));
  }
}
