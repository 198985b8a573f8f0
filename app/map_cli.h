#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "hycar/config/config_file.h"
#include "hycar/config/schema_registry.h"
#include "hycar/maps/maps_config.h"

namespace hycar::maps {
struct Environment;
}

namespace hycar::cli {

// Runs a command-line program body with the project's exit-code contract: 0 success, 2 bad
// input or usage (one line on stderr), 1 internal failure.
int run(int argc, char** argv, CLI::App& app, const std::function<int()>& body);

// The options every map tool shares: --config, --resolution, --robot-radius, --view. `config_help`
// says which sections the command reads from the config file.
struct MapOptions {
  std::string config;
  std::optional<double> resolution;
  std::optional<double> robot_radius;
  std::optional<int> view;  // [dxf] view
};
void add_map_options(
    CLI::App& app, MapOptions& options,
    const std::string& config_help = "INI file with [dxf], [grid], [topology] sections");

// --explain, for the commands that convert a blueprint.
void add_explain_flag(CLI::App& app, bool& explain);

// What a conversion inferred, on stdout before its summary: with `explain` everything
// maps::explain says; otherwise one line per layer whose role was inferred, if any.
void print_inferences(const maps::Environment& env, const maps::MapsConfig& config, bool explain);

// For Environment::build: with `explain`, what maps::explain says of a conversion that failed
// after the drawing was read, printed before the error line (which the caller prints); without,
// nothing. `config` must outlive the returned function.
std::function<void(const maps::Environment&)> explain_on_failure(const maps::MapsConfig& config,
                                                                 bool explain);

// The [dxf] the drawing was read with: the config's, with the inferred layer roles spelled out.
maps::MapsConfig effective_config(const maps::MapsConfig& config, const maps::Environment& env);

// The config file (or built-in defaults) with the command-line overrides applied. Its [dxf],
// [grid] and [topology] keys are checked, and its section names: against `sections` when given
// (the hycar program's registry, cli_support.h), else by name alone
// (config::program_sections.h), so that a map tool need not link the layers that read the rest.
maps::MapsConfig load_maps_config(const MapOptions& options, config::ConfigFile* file_out = nullptr,
                                  const config::SchemaRegistry* sections = nullptr);

// The body of hycar-dxf2grid and hycar-dxf2topo: IN.dxf -o PREFIX plus the map options, one
// summary line. Without topology it writes the grid exports, with it the topology exports.
int run_map_tool(int argc, char** argv, const std::string& name, const std::string& description,
                 bool topology);

// A file shipped with HyCAR (maps/trinity.dxf): as given if it exists, else under the data
// directory the build was made from.
std::filesystem::path shipped_file(const std::filesystem::path& relative);

}  // namespace hycar::cli
