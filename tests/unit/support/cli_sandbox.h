#pragma once

// Running the programs as a user does, in a scratch area per test: for the command-line tests.

#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/paths.h"
#include "support/read_file.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace hycar::test {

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
      std::filesystem::create_directories(dir_.file(d));
  }
  std::filesystem::path in(const std::string& name) const { return dir_.file("in") / name; }
  std::filesystem::path out(const std::string& name = {}) const {
    return name.empty() ? dir_.file("out") : dir_.file("out") / name;
  }
  std::filesystem::path cwd() const { return dir_.file("cwd"); }

  // Runs `program args` (program relative to the tools directory) in `cwd`; the shell only
  // redirects, so the exit status is the program's own (128 + n when killed by signal n).
  Result run(const std::string& program_and_args, const std::filesystem::path& cwd = {}) const {
    Result r;
    const std::filesystem::path log = dir_.file("log");
    r.command = program_and_args;
    const std::string cmd = "cd " + shell_quote((cwd.empty() ? this->cwd() : cwd).string()) +
                            " && " + program_and_args + " >" +
                            shell_quote((log / "stdout").string()) + " 2>" +
                            shell_quote((log / "stderr").string()) + " </dev/null";
    const int status = std::system(cmd.c_str());
    if (status != -1 && WIFEXITED(status))
      r.exit_code = WEXITSTATUS(status);
    r.out = read_file(log / "stdout");
    r.err = read_file(log / "stderr");
    return r;
  }

 private:
  TempDir dir_;
};

inline std::string exe(const std::string& name) {
  return shell_quote((kToolsDir / name).string());
}

inline void report(const Result& r) {
  UNSCOPED_INFO("command: " << r.command);
  UNSCOPED_INFO("exit code: " << r.exit_code);
  UNSCOPED_INFO("stdout: " << r.out);
  UNSCOPED_INFO("stderr: " << r.err);
}

inline std::filesystem::path trinity_dxf() {
  return kSourceDir / "maps" / "trinity.dxf";
}

}  // namespace hycar::test
