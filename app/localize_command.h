#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace hycar::cli {

// `hycar localize`: the localizer on a recorded MRPT rawlog.
struct LocalizeArgs {
  std::string rawlog;
  std::string map;
  std::string config;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<int> beams;
};

CLI::App* add_localize_command(CLI::App& app, LocalizeArgs& args);
int run_localize(const LocalizeArgs& args);

}  // namespace hycar::cli
