// Pins the Table 1 behaviour end to end, through the command a user types: the simulator and the
// localizer together, the paper's noise (5 % sonar, 10 % encoder, 1 % command), full 2700-cycle
// runs over several seeds. It goes through `hycar batch` and the run directories rather than
// library calls so that it holds unchanged while the localizer moves out of the simulator into
// the HyCAR controller (issue 11).
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "support/paths.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

// The value of `key` in `[section]` of an effective config.ini.
std::string ini_value(const std::string& text, const std::string& section, const std::string& key) {
  std::istringstream in(text);
  std::string line, current;
  while (std::getline(in, line)) {
    if (!line.empty() && line.front() == '[') {
      const auto close = line.find(']');
      current = close == std::string::npos ? std::string() : std::string(line, 1, close - 1);
      continue;
    }
    const std::string prefix = key + " = ";
    if (current == section && line.compare(0, prefix.size(), prefix) == 0)
      return std::string(line, prefix.size());
  }
  return {};
}

struct BatchRun {
  nlohmann::json metrics;
  std::string config;
};

// `hycar batch` of a shipped Table 1 scenario, seeds 1..runs, two at a time.
std::vector<BatchRun> batch(const std::string& scenario, int runs) {
  hycar::test::TempDir dir;
  const fs::path out = dir.file("out");
  std::ostringstream cmd;
  cmd << "'" << hycar::test::kHycarExecutable.string() << "' batch '"
      << (hycar::test::kSourceDir / "config/localization" / (scenario + ".ini")).string()
      << "' --runs " << runs << " --jobs 2 --seed 1 -o '" << out.string() << "' >'"
      << dir.file("log").string() << "' 2>&1";
  const int status = std::system(cmd.str().c_str());
  INFO(hycar::test::read_file(dir.file("log")));
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  std::vector<BatchRun> result;
  for (const auto& entry : fs::directory_iterator(out)) {
    if (!entry.is_directory())
      continue;
    BatchRun r;
    r.metrics =
        nlohmann::json::parse(hycar::test::read_file(entry.path() / "metrics.json"))["metrics"];
    r.config = hycar::test::read_file(entry.path() / "config.ini");
    result.push_back(std::move(r));
  }
  REQUIRE(result.size() == static_cast<std::size_t>(runs));
  return result;
}

void check_paper_noise(const BatchRun& r) {
  CHECK(std::stod(ini_value(r.config, "sonar", "noise")) == 0.05);
  CHECK(std::stod(ini_value(r.config, "robot", "encoder_noise")) == 0.10);
  CHECK(std::stod(ini_value(r.config, "robot", "command_noise")) == 0.01);
  CHECK(std::stoi(ini_value(r.config, "run", "cycles")) == 2700);
}

}  // namespace

TEST_CASE("Table 1 runs: local localization tracks from the first cycle", "[app][localization]") {
  for (const auto& r : batch("local", 3)) {
    check_paper_noise(r);
    const auto& m = r.metrics;
    CHECK(m["loc_converged"] == 1.0);
    CHECK(m["loc_found_cycle"] == 0.0);
    CHECK(m["loc_correct_cycles"].get<double>() >= 2650);
    CHECK(m["loc_error_xy_cm"].get<double>() < 1.0);
    CHECK(m["loc_certainty"].get<double>() > 0.9);
  }
}

TEST_CASE("Table 1 runs: global localization finds the robot well within the paper's time",
          "[app][localization]") {
  for (const auto& r : batch("global", 3)) {
    check_paper_noise(r);
    const auto& m = r.metrics;
    CHECK(m["loc_converged"] == 1.0);
    // The paper's mean is 674 cycles; ours were 15-315 on these seeds.
    CHECK(m["loc_found_cycle"].get<double>() <= 674);
    CHECK(m["loc_correct_cycles"].get<double>() >= 2700 - 674);
    CHECK(m["loc_error_xy_cm"].get<double>() < 1.0);
  }
}

TEST_CASE("Table 1 runs: a wrong initial pose is detected and corrected", "[app][localization]") {
  for (const auto& r : batch("relocalization", 3)) {
    check_paper_noise(r);
    const auto& m = r.metrics;
    CHECK(m["loc_converged"] == 1.0);
    CHECK(m["loc_detect_cycle"].get<double>() <= 50);
    CHECK(m["loc_found_cycle"].get<double>() <= 674);
    CHECK(m["loc_error_xy_cm"].get<double>() < 1.0);
  }
}
