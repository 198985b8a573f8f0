#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/read_file.h"

namespace hycar::test {

// `s` as one word for /bin/sh.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

struct ShellResult {
  int exit_code = -1;  // 128 + n when killed by signal n, -1 when it could not run
  std::string output;  // stdout and stderr together
};

// Runs `command` with /bin/sh, no standard input, its output captured through `log`.
inline ShellResult run_shell(const std::string& command, const std::filesystem::path& log) {
  const std::string full =
      "{ " + command + " ; } >" + shell_quote(log.string()) + " 2>&1 </dev/null";
  const int status = std::system(full.c_str());
  ShellResult r;
  if (status != -1 && WIFEXITED(status))
    r.exit_code = WEXITSTATUS(status);
  r.output = read_file(log);
  return r;
}

inline std::size_t count_lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')) +
         (!s.empty() && s.back() != '\n' ? 1 : 0);
}

}  // namespace hycar::test
