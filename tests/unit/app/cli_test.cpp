// End-to-end tests of the executables: exit codes, the single stderr line of a failure, and
// that a failed run leaves no output behind.
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hycar/maps/dxf_writer.h"
#include "support/blueprints.h"
#include "support/cli_sandbox.h"
#include "support/dir_entries.h"
#include "support/paths.h"
#include "support/read_file.h"
#include "support/shell.h"
#include "support/temp_dir.h"
#include "support/write_file.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using hycar::test::count_lines;
using hycar::test::entries_of;
using hycar::test::exe;
using hycar::test::kHycarExecutable;
using hycar::test::kSourceDir;
using hycar::test::kToolsDir;
using hycar::test::report;
using hycar::test::Result;
using hycar::test::Sandbox;
using hycar::test::shell_quote;
using hycar::test::trinity_dxf;
using hycar::test::write_file;

namespace {

enum class Tool { Grid, Topo, Maps };

const char* tool_name(Tool t) {
  switch (t) {
    case Tool::Grid:
      return "hycar-dxf2grid";
    case Tool::Topo:
      return "hycar-dxf2topo";
    case Tool::Maps:
      return "hycar maps";
  }
  return "?";
}

// The command line of `tool` converting `dxf` into the sandbox's output directory.
std::string command(Tool tool, const fs::path& dxf, const Sandbox& box,
                    const std::string& extra = {}) {
  const std::string in = shell_quote(dxf.string());
  switch (tool) {
    case Tool::Grid:
      return exe("hycar-dxf2grid") + " " + in + " -o " + shell_quote(box.out("x").string()) + extra;
    case Tool::Topo:
      return exe("hycar-dxf2topo") + " " + in + " -o " + shell_quote(box.out("x").string()) + extra;
    case Tool::Maps:
      return exe("hycar") + " maps " + in + " -o " + shell_quote(box.out("outdir").string()) +
             extra;
  }
  return {};
}

// The bad-input contract: status 2, exactly one stderr line naming every one of `names`, no
// summary, and nothing written, not even `hycar maps`' own output directory.
void check_bad_input(const Result& r, const Sandbox& box, const std::vector<std::string>& names) {
  report(r);
  CHECK(r.exit_code == 2);
  CHECK(count_lines(r.err) == 1);
  for (const std::string& n : names)
    CHECK_THAT(r.err, Contains(n));
  CHECK(r.out.empty());
  CHECK(entries_of(box.out()).empty());
  CHECK(entries_of(box.cwd()).empty());
}

void check_tools(const std::vector<Tool>& tools, const Sandbox& box, const fs::path& dxf,
                 const std::string& extra, const std::vector<std::string>& names) {
  for (Tool t : tools) {
    INFO(tool_name(t));
    check_bad_input(box.run(command(t, dxf, box, extra)), box, names);
  }
}

const std::vector<Tool> kAllTools = {Tool::Grid, Tool::Topo, Tool::Maps};
const std::vector<Tool> kConverters = {Tool::Grid, Tool::Topo};

fs::path two_rooms_dxf(const Sandbox& box, const hycar::test::TwoRooms& spec = {}) {
  const fs::path p = box.in("two_rooms.dxf");
  hycar::test::write_two_rooms(p, spec);
  return p;
}

// Two parallel walls 1 m apart, which enclose nothing; with `door_line`, a door line across one
// end as well.
fs::path two_lines_dxf(const Sandbox& box, bool door_line) {
  const fs::path p = box.in("two_lines.dxf");
  hycar::test::write_two_lines(p, door_line);
  return p;
}

}  // namespace
TEST_CASE("cli: a missing DXF is named", "[cli]") {
  Sandbox box;
  const fs::path dxf = box.in("missing.dxf");
  check_tools(kAllTools, box, dxf, "", {dxf.string()});
}

TEST_CASE("cli: an empty DXF is named", "[cli]") {
  Sandbox box;
  const fs::path dxf = box.in("empty.dxf");
  write_file(dxf, "");
  check_tools(kAllTools, box, dxf, "", {dxf.string()});
}

TEST_CASE("cli: a truncated DXF is named", "[cli]") {
  Sandbox box;
  const std::string whole = hycar::test::read_file(two_rooms_dxf(box));
  REQUIRE(whole.size() > 100);
  const fs::path dxf = box.in("half.dxf");
  write_file(dxf, whole.substr(0, whole.size() / 2));
  check_tools(kAllTools, box, dxf, "", {dxf.string(), "truncated"});
}

TEST_CASE("cli: a text file is not a DXF", "[cli]") {
  Sandbox box;
  const fs::path dxf = box.in("notes.dxf");
  write_file(dxf, "Shopping list\n- milk\n- bread\n");
  check_tools(kAllTools, box, dxf, "", {dxf.string()});
}

TEST_CASE("cli: a DXF without usable wall geometry is named", "[cli]") {
  Sandbox box;
  const fs::path dxf = box.in("nowalls.dxf");
  hycar::maps::DxfWriter w(6);
  w.text("LABELS", 0, 0, 1, "just a label");
  w.line("SOMETHING", 0, 0, 1, 1);
  w.save(dxf);
  check_tools(kAllTools, box, dxf, "", {dxf.string()});
}

TEST_CASE("cli: walls that enclose no free space are named", "[cli]") {
  Sandbox box;
  const fs::path dxf = two_lines_dxf(box, false);
  check_tools(kAllTools, box, dxf, "", {dxf.string()});
}

TEST_CASE("cli: --explain tells what was inferred from a plan that then fails", "[cli]") {
  Sandbox box;
  const fs::path dxf = two_lines_dxf(box, true);
  for (Tool t : kAllTools) {
    INFO(tool_name(t));
    const Result r = box.run(command(t, dxf, box, " --explain"));
    report(r);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Contains(dxf.string()) && Contains("enclose no free space"));
    CHECK_THAT(
        r.out,
        Contains("units: metres ($INSUNITS 6)") && Contains("  layer WALLS: walls") &&
            Contains("  layer DOORS: doors") &&
            Contains("wall style: 2 wall faces (outlines) on WALLS") &&
            Contains("  layer WALLS: single lines, 2 segments, 0 % of their length paired") &&
            Contains("doors in the drawing: 1 (0 from swing arcs, 1 door lines)"));
    CHECK_THAT(r.out, !Contains("topology:"));
  }
}

TEST_CASE("cli: unknown drawing units are named", "[cli]") {
  Sandbox box;
  // $INSUNITS 3 is miles, which HyCAR does not take.
  const fs::path dxf = two_rooms_dxf(box, {.insunits = 3});
  check_tools(kAllTools, box, dxf, "", {dxf.string(), "INSUNITS"});
}

TEST_CASE("cli: a resolution of zero or below is a usage error", "[cli]") {
  Sandbox box;
  for (const char* value : {"0", "-1"}) {
    INFO("--resolution " << value);
    check_tools(kAllTools, box, trinity_dxf(), std::string(" --resolution ") + value,
                {"--resolution"});
  }
}

TEST_CASE("cli: resolution 0 in a config file names file, section, key and line", "[cli]") {
  Sandbox box;
  const fs::path ini = box.in("zero.ini");
  write_file(ini, "; coarse\n[grid]\nresolution = 0\n");
  check_tools(kAllTools, box, trinity_dxf(), " --config " + shell_quote(ini.string()),
              {ini.string() + ":3:", "[grid]", "resolution"});
}

TEST_CASE("cli: an unknown config key names the nearest valid one", "[cli]") {
  Sandbox box;
  const fs::path ini = box.in("typo.ini");
  write_file(ini, "[grid]\nresolutoin = 0.02\n");
  check_tools(kAllTools, box, trinity_dxf(), " --config " + shell_quote(ini.string()),
              {ini.string() + ":2:", "resolutoin", "did you mean 'resolution'"});
}

TEST_CASE("cli: an unknown config section names the nearest valid one", "[cli]") {
  Sandbox box;
  const fs::path ini = box.in("section.ini");
  write_file(ini, "[dxf]\nunits = m\n[gird]\nresolution = 0.02\n");
  check_tools(kAllTools, box, trinity_dxf(), " --config " + shell_quote(ini.string()),
              {ini.string() + ":3:", "[gird]", "[grid]"});
}

TEST_CASE("cli: a missing config file is named", "[cli]") {
  Sandbox box;
  const fs::path ini = box.in("absent.ini");
  check_tools(kAllTools, box, trinity_dxf(), " --config " + shell_quote(ini.string()),
              {ini.string()});
}

// The grid-size check knows the key; the line must also name the blueprint it was for.
TEST_CASE("cli: a grid over the memory cap is refused naming the file", "[cli]") {
  Sandbox box;
  const fs::path ini = box.in("small.ini");
  write_file(ini, "[grid]\nmax_memory_mib = 1\n");
  for (Tool t : kAllTools) {
    INFO(tool_name(t));
    const Result r = box.run(command(
        t, trinity_dxf(), box, " --config " + shell_quote(ini.string()) + " --resolution 0.001"));
    check_bad_input(r, box, {"max_memory_mib"});
    const bool names_a_file = r.err.find(trinity_dxf().string()) != std::string::npos ||
                              r.err.find(ini.string()) != std::string::npos;
    CHECK(names_a_file);
  }
}

TEST_CASE("cli: a grid over the memory cap is refused before anything is written", "[cli]") {
  Sandbox box;
  const fs::path ini = box.in("small.ini");
  write_file(ini, "[grid]\nmax_memory_mib = 1\n");
  for (Tool t : kAllTools) {
    INFO(tool_name(t));
    const Result r = box.run(command(
        t, trinity_dxf(), box, " --config " + shell_quote(ini.string()) + " --resolution 0.001"));
    check_bad_input(r, box, {"[grid] max_memory_mib"});
  }
}

TEST_CASE("cli: an output prefix in a missing directory makes it", "[cli]") {
  for (const Tool t : kAllTools) {
    INFO(tool_name(t));
    Sandbox box;
    const fs::path dir = box.out("new") / "deeper";
    const std::string program = t == Tool::Maps ? exe("hycar") + " maps" : exe(tool_name(t));
    const fs::path out = t == Tool::Maps ? dir : dir / "x";
    const Result r = box.run(program + " " + shell_quote(trinity_dxf().string()) + " -o " +
                             shell_quote(out.string()));
    report(r);
    CHECK(r.exit_code == 0);
    const std::string stem = t == Tool::Maps ? "trinity" : "x";
    CHECK(fs::exists(dir / (stem + (t == Tool::Grid ? ".gridmap.gz" : ".topo.json"))));
    CHECK(entries_of(box.cwd()).empty());
  }
}

TEST_CASE("cli: a missing output directory is not made when the conversion fails", "[cli]") {
  for (const Tool t : kAllTools) {
    INFO(tool_name(t));
    Sandbox box;
    const std::string program = t == Tool::Maps ? exe("hycar") + " maps" : exe(tool_name(t));
    const fs::path out = box.out("new") / "x";
    const Result r = box.run(program + " " + shell_quote(box.in("missing.dxf").string()) + " -o " +
                             shell_quote(out.string()));
    check_bad_input(r, box, {"missing.dxf"});
    CHECK_FALSE(fs::exists(box.out("new")));
  }
}

TEST_CASE("cli: an output directory that cannot be made is refused before the conversion",
          "[cli]") {
  Sandbox box;
  // A file where a directory of the prefix should be.
  write_file(box.out("file"), "not a directory\n");
  const fs::path prefix = box.out("file") / "sub" / "x";
  for (const Tool t : kConverters) {
    INFO(tool_name(t));
    const Result r = box.run(exe(tool_name(t)) + " " + shell_quote(trinity_dxf().string()) +
                             " -o " + shell_quote(prefix.string()));
    report(r);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Contains(prefix.string()) && Contains("is not a directory"));
    CHECK(r.out.empty());
    CHECK(entries_of(box.out()) == std::set<std::string>{"file"});
  }
}

TEST_CASE("cli: an output prefix under /proc is refused", "[cli]") {
  Sandbox box;
  for (const char* tool : {"hycar-dxf2grid", "hycar-dxf2topo"}) {
    INFO(tool);
    const Result r = box.run(exe(tool) + " " + shell_quote(trinity_dxf().string()) + " -o /proc/x");
    check_bad_input(r, box, {"/proc/x"});
  }
  // `hycar maps -o` names a directory to create; /proc refuses that too.
  const Result r =
      box.run(exe("hycar") + " maps " + shell_quote(trinity_dxf().string()) + " -o /proc/x");
  check_bad_input(r, box, {"/proc/x"});
}

// The outputs are written as a set: when a later file cannot be written the earlier ones must
// not stay, and the line must give the real reason.
TEST_CASE("cli: a run failing on a later output leaves none of the earlier ones", "[cli]") {
  struct Case {
    std::string program;
    std::string output;
    std::string blocker;
  };
  for (const Case& c : std::vector<Case>{{"hycar-dxf2grid", "t", "t.gridmap.gz"},
                                         {"hycar-dxf2topo", "t", "t.dot"},
                                         {"hycar maps", "m", "m/config.ini"}}) {
    INFO(c.program << " with a directory where " << c.blocker << " goes");
    Sandbox box;
    // A directory where an output file must go makes that one write fail.
    fs::create_directories(box.out(c.blocker));
    const std::string program = c.program == "hycar maps" ? exe("hycar") + " maps" : exe(c.program);
    const Result r = box.run(program + " " + shell_quote(trinity_dxf().string()) + " -o " +
                             shell_quote(box.out(c.output).string()));
    report(r);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Contains(box.out(c.blocker).string()));
    CHECK_THAT(r.err, !Contains("Success"));
    const fs::path dir = box.out(c.blocker).parent_path();
    CHECK(entries_of(dir) == std::set<std::string>{box.out(c.blocker).filename().string()});
  }
}

// MRPT's parse error arrives with its call-stack dump; only one line may reach stderr.
TEST_CASE("cli: a config preprocessing error is one line", "[cli]") {
  Sandbox box;
  const fs::path ini = box.in("vars.ini");
  write_file(ini, "[grid]\nresolution = ${UNDEFINED}\n");
  check_tools(kAllTools, box, trinity_dxf(), " --config " + shell_quote(ini.string()),
              {ini.string()});
}

TEST_CASE("cli: hycar-dxf2grid converts trinity.dxf", "[cli]") {
  Sandbox box;
  const Result r = box.run(exe("hycar-dxf2grid") + " " + shell_quote(trinity_dxf().string()) +
                           " -o " + shell_quote(box.out("t").string()));
  report(r);
  REQUIRE(r.exit_code == 0);
  CHECK(count_lines(r.out) == 1);
  CHECK_THAT(r.out, Contains("extent") && Contains("cells"));
  // The grid tool builds no topology.
  CHECK_THAT(r.out, !Contains("regions"));
  CHECK(entries_of(box.out()) == std::set<std::string>{"t.png", "t.gridmap.gz", "t.pgm", "t.yaml",
                                                       "t.cspace.png", "t.cspace.gridmap.gz"});
  CHECK(entries_of(box.cwd()).empty());
  for (const std::string& f : entries_of(box.out())) {
    INFO(f);
    CHECK(fs::file_size(box.out(f)) > 0);
  }
}

TEST_CASE("cli: hycar-dxf2grid writes no configuration space at robot radius 0", "[cli]") {
  Sandbox box;
  const Result r = box.run(exe("hycar-dxf2grid") + " " + shell_quote(trinity_dxf().string()) +
                           " -o " + shell_quote(box.out("t").string()) + " --robot-radius 0");
  report(r);
  REQUIRE(r.exit_code == 0);
  CHECK(entries_of(box.out()) == std::set<std::string>{"t.png", "t.gridmap.gz", "t.pgm", "t.yaml"});
}

TEST_CASE("cli: hycar-dxf2topo converts trinity.dxf", "[cli]") {
  Sandbox box;
  const Result r = box.run(exe("hycar-dxf2topo") + " " + shell_quote(trinity_dxf().string()) +
                           " -o " + shell_quote(box.out("t").string()));
  report(r);
  REQUIRE(r.exit_code == 0);
  CHECK(count_lines(r.out) == 1);
  CHECK_THAT(r.out, Contains("regions") && Contains("edges") && Contains("portals"));
  CHECK(entries_of(box.out()) == std::set<std::string>{"t.topo.json", "t.dot", "t.topo.png"});
  CHECK(entries_of(box.cwd()).empty());
  CHECK_THAT(hycar::test::read_file(box.out("t.topo.json")),
             Contains("\"format\": \"hycar-topo\"") || Contains("\"format\":\"hycar-topo\""));
}

TEST_CASE("cli: hycar-dxf2topo output is byte-identical from run to run", "[cli]") {
  Sandbox box;
  for (const char* prefix : {"a", "b"}) {
    const Result r = box.run(exe("hycar-dxf2topo") + " " + shell_quote(trinity_dxf().string()) +
                             " -o " + shell_quote(box.out(prefix).string()));
    report(r);
    REQUIRE(r.exit_code == 0);
  }
  const std::string a = hycar::test::read_file(box.out("a.topo.json"));
  REQUIRE_FALSE(a.empty());
  CHECK(a == hycar::test::read_file(box.out("b.topo.json")));
  CHECK(hycar::test::read_file(box.out("a.dot")) == hycar::test::read_file(box.out("b.dot")));
}

TEST_CASE("cli: hycar maps with no DXF converts the shipped arena", "[cli]") {
  Sandbox box;
  // From the source tree, where the default maps/trinity.dxf resolves, but writing elsewhere.
  const Result r =
      box.run(exe("hycar") + " maps -o " + shell_quote(box.out("outdir").string()), kSourceDir);
  report(r);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("regions") && Contains("trinity"));
  CHECK(entries_of(box.out()) == std::set<std::string>{"outdir"});
  CHECK(entries_of(box.out("outdir")) ==
        std::set<std::string>{"trinity.png", "trinity.gridmap.gz", "trinity.pgm", "trinity.yaml",
                              "trinity.cspace.png", "trinity.cspace.gridmap.gz",
                              "trinity.topo.json", "trinity.dot", "trinity.topo.png",
                              "config.ini"});
}

TEST_CASE("cli: --version of each program exits 0 with the version", "[cli]") {
  Sandbox box;
  for (const char* tool : {"hycar", "hycar-dxf2grid", "hycar-dxf2topo"}) {
    INFO(tool);
    const Result r = box.run(exe(tool) + " --version");
    report(r);
    CHECK(r.exit_code == 0);
    CHECK(count_lines(r.out) == 1);
    CHECK_THAT(r.out, Catch::StartsWith("hycar "));
    CHECK(r.err.empty());
  }
}

TEST_CASE("cli: --help of each program exits 0 with its usage", "[cli]") {
  Sandbox box;
  for (const std::string args :
       {"hycar --help", "hycar maps --help", "hycar-dxf2grid --help", "hycar-dxf2topo --help"}) {
    INFO(args);
    const auto space = args.find(' ');
    const Result r = box.run(exe(args.substr(0, space)) + args.substr(space));
    report(r);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("Usage"));
    CHECK(r.err.empty());
  }
  const Result r = box.run(exe("hycar-dxf2grid") + " --help");
  CHECK_THAT(r.out, Contains("--resolution") && Contains("--config") && Contains("-o"));
}

TEST_CASE("cli: a converter without its arguments is a usage error", "[cli]") {
  Sandbox box;
  for (const char* tool : {"hycar-dxf2grid", "hycar-dxf2topo"}) {
    INFO(tool);
    const Result r = box.run(exe(tool));
    report(r);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK(entries_of(box.cwd()).empty());
  }
}

// `hycar config` prints the effective configuration; fed back with --config it is accepted.
TEST_CASE("cli: the effective configuration hycar prints loads back", "[cli]") {
  Sandbox box;
  const Result dump = box.run(exe("hycar") + " config");
  report(dump);
  REQUIRE(dump.exit_code == 0);
  const fs::path ini = box.in("effective.ini");
  write_file(ini, dump.out);
  const Result again = box.run(exe("hycar") + " config --config " + shell_quote(ini.string()));
  report(again);
  CHECK(again.exit_code == 0);
  CHECK(again.out == dump.out);
}
