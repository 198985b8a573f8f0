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
using hycar::test::kHycarExecutable;
using hycar::test::kSourceDir;
using hycar::test::kToolsDir;
using hycar::test::shell_quote;
using hycar::test::TempDir;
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

struct Result {
  std::string command;
  int exit_code = -1;
  std::string out;
  std::string err;
};

// A scratch area per test: inputs in in/, outputs in out/, the tool's working directory cwd/
// (to catch stray temporaries) and the captured streams in log/, kept apart from out/ so that
// "out/ is empty" means the tool wrote nothing.
class Sandbox {
 public:
  Sandbox() {
    for (const char* d : {"in", "out", "cwd", "log"})
      fs::create_directories(dir_.file(d));
  }
  fs::path in(const std::string& name) const { return dir_.file("in") / name; }
  fs::path out(const std::string& name = {}) const {
    return name.empty() ? dir_.file("out") : dir_.file("out") / name;
  }
  fs::path cwd() const { return dir_.file("cwd"); }

  // Runs `program args` (program relative to the tools directory) in `cwd`; the shell only
  // redirects, so the exit status is the program's own (128 + n when killed by signal n).
  Result run(const std::string& program_and_args, const fs::path& cwd = {}) const {
    Result r;
    const fs::path log = dir_.file("log");
    r.command = program_and_args;
    const std::string cmd = "cd " + shell_quote((cwd.empty() ? this->cwd() : cwd).string()) +
                            " && " + program_and_args + " >" +
                            shell_quote((log / "stdout").string()) + " 2>" +
                            shell_quote((log / "stderr").string()) + " </dev/null";
    const int status = std::system(cmd.c_str());
    if (status != -1 && WIFEXITED(status))
      r.exit_code = WEXITSTATUS(status);
    r.out = hycar::test::read_file(log / "stdout");
    r.err = hycar::test::read_file(log / "stderr");
    return r;
  }

 private:
  TempDir dir_;
};

std::string exe(const std::string& name) {
  return shell_quote((kToolsDir / name).string());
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

void report(const Result& r) {
  UNSCOPED_INFO("command: " << r.command);
  UNSCOPED_INFO("exit code: " << r.exit_code);
  UNSCOPED_INFO("stdout: " << r.out);
  UNSCOPED_INFO("stderr: " << r.err);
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

fs::path trinity_dxf() {
  return kSourceDir / "maps" / "trinity.dxf";
}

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

namespace {

std::string scenario_text(const std::string& extra) {
  return hycar::test::paper_robot_in_trinity() +
         "[run]\ncycles = 100\n[controller]\ntype = trajectory\nwaypoints = 2.23 1.60, 2.23 "
         "2.23\n" +
         extra;
}

}  // namespace

TEST_CASE("cli: hycar run records a run and refuses bad scenarios in one line", "[cli]") {
  Sandbox box;
  write_file(box.in("good.ini"), scenario_text(""));
  const Result ok = box.run(exe("hycar") + " run " + shell_quote(box.in("good.ini").string()) +
                            " --seed 4 -o " + shell_quote(box.out("r").string()));
  CHECK(ok.exit_code == 0);
  CHECK(entries_of(box.out("r")) ==
        std::set<std::string>{"config.ini", "cycles.csv", "figure.png", "metrics.json", "seed",
                              "timing.json", "trajectory_odom.tum", "trajectory_true.tum"});
  CHECK(hycar::test::read_file(box.out("r") / "seed") == "4\n");

  struct Bad {
    const char* name;
    std::string text;
    const char* needle;
  };
  const Bad cases[] = {
      {"key.ini", scenario_text("[robot]\nwheelbas = 1\n"), "wheelbase"},
      {"pose.ini", scenario_text("[robot]\nstart_x = 0.5\nstart_y = 1.265\n"), "overlaps"},
      {"sensor.ini", scenario_text("[sonar]\nmin_range = 3\n"), "max_range"},
      {"plugin.ini", scenario_text("[controller]\ntype = plugin\nlibrary = /nonexistent.so\n"),
       "nonexistent.so"}};
  for (const auto& c : cases) {
    INFO(c.name);
    write_file(box.in(c.name), c.text);
    const Result r = box.run(exe("hycar") + " run " + shell_quote(box.in(c.name).string()) +
                             " -o " + shell_quote(box.out(std::string("bad-") + c.name).string()));
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Contains(c.needle));
    CHECK_FALSE(fs::exists(box.out(std::string("bad-") + c.name)));
  }
  const Result missing = box.run(exe("hycar") + " run " + shell_quote(box.in("none.ini").string()));
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Contains("none.ini"));
}

TEST_CASE("cli: hycar batch summarises and skips finished runs", "[cli]") {
  Sandbox box;
  write_file(box.in("good.ini"), scenario_text(""));
  const std::string cmd = exe("hycar") + " batch " + shell_quote(box.in("good.ini").string()) +
                          " --runs 3 --jobs 2 -o " + shell_quote(box.out("b").string());
  const Result first = box.run(cmd);
  CHECK(first.exit_code == 0);
  CHECK_THAT(first.out, Contains("3 runs done"));
  CHECK(fs::exists(box.out("b") / "summary.csv"));
  CHECK(fs::exists(box.out("b") / "run-002" / "metrics.json"));
  const Result again = box.run(cmd);
  CHECK(again.exit_code == 0);
  CHECK_THAT(again.out, Contains("3 already finished"));
}

// hycar plan: the deliberative layer from the command line (issue 10).
namespace {

std::string plan_cmd(const std::string& args) {
  return shell_quote(kHycarExecutable.string()) + " plan " + shell_quote(trinity_dxf().string()) +
         " " + args;
}

}  // namespace

TEST_CASE("cli: hycar plan writes plan.json and plan.png", "[cli][plan]") {
  Sandbox box;
  const auto r = box.run(
      plan_cmd("--from 2.23,1.14 --to 'Room 1' --compare -o " + shell_quote(box.out().string())));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(entries_of(box.out()) == std::set<std::string>{"config.ini", "plan.json", "plan.png"});
  const auto j = nlohmann::json::parse(hycar::test::read_file(box.out("plan.json")));
  CHECK(j["planner"] == "hierarchical");
  CHECK(j["found"] == true);
  CHECK(j["waypoints"].size() >= 2);
  CHECK(j["length_m"].get<double>() > 1.0);
  CHECK(j["min_clearance_m"].get<double>() >= 0.05);
  for (const char* k : {"dijkstra", "astar", "smoothing", "total"})
    CHECK(j["time_ms"].contains(k));
  CHECK(j["region_route"].size() >= 2);
  for (const char* p : {"hierarchical", "astar", "mrpt"})
    CHECK(j["compare"][p]["found"] == true);
}

TEST_CASE("cli: hycar plan exits 3 naming the regions cut off", "[cli][plan]") {
  Sandbox box;
  // Room 3's doorway walled up.
  const auto r = box.run(plan_cmd("--from 2.23,1.14 --to 'Room 3' --block 1.15,0.30,1.35,0.95 -o " +
                                  shell_quote(box.out().string())));
  CHECK(r.exit_code == 3);
  CHECK(count_lines(r.err) == 1);
  CHECK_THAT(r.err, Contains("cut off") && Contains("Room 3"));
  const auto j = nlohmann::json::parse(hycar::test::read_file(box.out("plan.json")));
  CHECK(j["found"] == false);
}

TEST_CASE("cli: hycar plan refuses bad places in one line, writing nothing", "[cli][plan]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--from 5,1 --to 1,1", "outside the map"},
      {"--from 2.23,1.14 --to 0.0,0.0", "inside a wall"},
      {"--from 2.23,1.14 --to 0.045,1.0", "closer than the robot radius"},
      {"--from 2.23,1.14 --to 'Rom 3'", "did you mean 'Room 3'"},
      {"--from 2.23,1.14x --to 1,1", "is not a point"},
      {"--from 2.23,1.14 --to 1,1 --block 1,2,3", "is not a box"},
  };
  for (const auto& [args, message] : cases) {
    Sandbox box;
    const auto r = box.run(plan_cmd(args + " -o " + shell_quote(box.out().string())));
    INFO(args << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Contains(message));
    CHECK(entries_of(box.out()).empty());
  }
  Sandbox box;
  const auto r =
      box.run(plan_cmd("--from 2.23,1.14 --to 0.0,0.0 -o " + shell_quote(box.out().string())));
  CHECK_THAT(r.err, Contains("nearest free point"));
}

TEST_CASE("cli: hycar plan-batch reports every planner on every task", "[cli][plan]") {
  Sandbox box;
  write_file(box.in("tiny.ini"), "[planning]\nmap = " + trinity_dxf().string() +
                                     "\nstart = 2.23 1.14\ngoals = Room 1, 0.12 1.55\n"
                                     "pairs = Room 4 -> Room 3\nrepeat = 2\n");
  const auto r =
      box.run(shell_quote(kHycarExecutable.string()) + " plan-batch " +
              shell_quote(box.in("tiny.ini").string()) + " -o " + shell_quote(box.out().string()));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(entries_of(box.out()) ==
        std::set<std::string>{"REPORT.md", "config.ini", "summary.csv", "summary.json"});
  const auto j = nlohmann::json::parse(hycar::test::read_file(box.out("summary.json")));
  REQUIRE(j["tasks"].size() == 3);
  for (const auto& t : j["tasks"]) {
    CHECK(t["hierarchical"]["found"] == true);
    CHECK(t["length_ratio"].get<double>() <= 1.05);
  }
}

TEST_CASE("cli: hycar plan-batch names a bad task's key", "[cli][plan]") {
  Sandbox box;
  write_file(box.in("bad.ini"), "[planning]\nmap = " + trinity_dxf().string() +
                                    "\nstart = 2.23 1.14\ngoals = Room 1, Room 9\n");
  const auto r =
      box.run(shell_quote(kHycarExecutable.string()) + " plan-batch " +
              shell_quote(box.in("bad.ini").string()) + " -o " + shell_quote(box.out().string()));
  CHECK(r.exit_code == 2);
  CHECK(count_lines(r.err) == 1);
  CHECK_THAT(r.err, Contains("[planning] goals goal 2") && Contains("Room 9"));
  CHECK(entries_of(box.out()).empty());
}

TEST_CASE("cli: hycar config --sequencer-dot draws the sequencer automaton", "[cli]") {
  Sandbox box;
  const Result r = box.run(exe("hycar") + " config --sequencer-dot");
  report(r);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("digraph sequencer {", 0) == 0);
  CHECK(r.out.find("following -> goal_reached") != std::string::npos);
  CHECK(r.out.find("recovering -> planning") != std::string::npos);
  CHECK(r.out.back() == '\n');
}

namespace {

// `hycar run` on the tour with `extra` appended must stop with one line on stderr and exit 2,
// writing nothing; the line is returned.
std::string refused_tour_run(const std::string& extra) {
  Sandbox box;
  const fs::path ini = box.in("bad.ini");
  write_file(ini, "@include " + (kSourceDir / "config/navigation/trinity-tour.ini").string() +
                      "\n" + extra);
  const Result r = box.run(exe("hycar") + " run " + shell_quote(ini.string()) + " -o " +
                           shell_quote(box.out("run").string()));
  report(r);
  CHECK(r.exit_code == 2);
  CHECK(count_lines(r.err) == 1);
  CHECK(entries_of(box.out()).empty());
  return r.err;
}

}  // namespace

TEST_CASE("cli: a mission goal in a wall stops hycar run with one line and exit 2", "[cli]") {
  const std::string err = refused_tour_run("[mission]\ngoals = Room 3, 1.24 0.20\n");
  CHECK_THAT(err, Catch::Contains("[mission] goals"));
  CHECK_THAT(err, Catch::Contains("goal 2"));
}

TEST_CASE("cli: real-time timing on one thread stops hycar run with one line and exit 2", "[cli]") {
  const std::string err = refused_tour_run("[hycar]\ntiming = realtime\nthreaded = false\n");
  CHECK_THAT(err, Catch::Contains("[hycar] threaded"));
  CHECK_THAT(err, Catch::Contains("timing = realtime"));
}

TEST_CASE("cli: inferred layer roles are printed, explained and written into config.ini",
          "[cli][corpus]") {
  Sandbox box;
  const std::string german =
      shell_quote((fs::path(HYCAR_TEST_DATA_DIR) / "plans" / "german.dxf").string());
  const Result r =
      box.run(exe("hycar") + " maps " + german + " -o " + shell_quote(box.out("m").string()));
  report(r);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("layer Wand: walls (name: wand); ") &&
                        Contains("layer T\xC3\xBCr: doors (name: t\xC3\xBCr); 3 ARC, 3 LINE") &&
                        Contains("4 layer roles inferred (Beschriftung: labels, Fenster: walls, "));
  const std::string ini = hycar::test::read_file(box.out("m") / "config.ini");
  CHECK_THAT(ini, Contains("wall_layers = WALL*,A-WALL*,Fenster,Wand\n") &&
                      Contains("door_layers = DOOR*,A-DOOR*,T\xC3\xBCr\n") &&
                      Contains("label_layers = LABEL*,A-ANNO*,TEXT*,A-AREA-IDEN*,Beschriftung\n"));
  // The written config reads the drawing as the inference did, with nothing left to infer.
  const Result again =
      box.run(exe("hycar-dxf2topo") + " " + german + " -o " + shell_quote(box.out("t").string()) +
              " --config " + shell_quote((box.out("m") / "config.ini").string()) + " --explain");
  report(again);
  REQUIRE(again.exit_code == 0);
  CHECK_THAT(again.out, Contains("units: metres ($INSUNITS 6)") &&
                            Contains("  layer Wand: walls (pattern Wand); ") &&
                            Contains("  layer Wand: double lines, 36 segments, 96 % of their "
                                     "length paired within 0.35 m") &&
                            Contains("topology: 3 rooms in 3 regions, 3 door portals"));
  CHECK_THAT(again.out, !Contains("inferred"));
}
