#include "map_cli.h"

#include <cstdio>
#include <exception>
#include <iostream>

#include "hycar/config/program_sections.h"
#include "hycar/core/input_error.h"
#include "hycar/core/progress.h"
#include "hycar/core/version.h"
#include "hycar/maps/environment.h"
#include "hycar/maps/map_explanation.h"
#include "hycar/maps/map_outputs.h"

namespace hycar::cli {

int run(int argc, char** argv, CLI::App& app, const std::function<int()>& body) {
  app.set_version_flag("--version", std::string("hycar ") + kVersion);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

namespace {

// CLI11's own range checks print the largest double in full; this says what is meant.
CLI::Validator positive_length(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& text) -> std::string {
        double v = 0;
        try {
          v = std::stod(text);
        } catch (const std::exception&) {
          return "'" + text + "' is not a number";
        }
        if (v > 0 || (zero_allowed && v == 0))
          return {};
        return "must be " + std::string(zero_allowed ? ">= 0" : "> 0") + " m, got " + text;
      },
      zero_allowed ? "M>=0" : "M>0");
}

}  // namespace

void add_map_options(CLI::App& app, MapOptions& options, const std::string& config_help) {
  app.add_option("--config", options.config, config_help);
  app.add_option("--resolution", options.resolution, "grid cell size in m (overrides [grid])")
      ->check(positive_length(false));
  app.add_option("--robot-radius", options.robot_radius,
                 "robot radius in m for the configuration space and portal widths")
      ->check(positive_length(true));
  app.add_option("--view", options.view,
                 "which of the file's separate drawings to convert, from 1 (overrides [dxf] view; "
                 "hycar maps --views lists them)")
      ->check(CLI::Range(1, 1000));
}

void add_explain_flag(CLI::App& app, bool& explain) {
  app.add_flag("--explain", explain,
               "tell what was inferred: units and where they came from, every layer's role and "
               "why, how walls were read, rooms and doors");
}

void print_inferences(const maps::Environment& env, const maps::MapsConfig& config, bool explain) {
  const auto lines = explain ? maps::explain(env, config) : maps::inferred_layer_lines(env);
  for (const auto& line : lines)
    std::cout << line << "\n";
}

std::function<void(const maps::Environment&)> explain_on_failure(const maps::MapsConfig& config,
                                                                 bool explain) {
  if (!explain)
    return {};
  return [&config](const maps::Environment& partial) {
    for (const auto& line : maps::explain(partial, config))
      std::cout << line << "\n";
    std::cout.flush();
  };
}

maps::MapsConfig effective_config(const maps::MapsConfig& config, const maps::Environment& env) {
  maps::MapsConfig effective = config;
  effective.dxf = maps::with_inferred_roles(config.dxf, env.drawing.layer_roles);
  return effective;
}

maps::MapsConfig load_maps_config(const MapOptions& options, config::ConfigFile* file_out,
                                  const config::SchemaRegistry* sections) {
  const config::ConfigFile file =
      options.config.empty() ? config::ConfigFile() : config::ConfigFile::load(options.config);
  if (sections != nullptr)
    sections->check_sections(file);
  else
    config::check_program_sections(file);
  maps::MapsConfig c = maps::MapsConfig::load(file);
  if (options.resolution)
    c.grid.resolution = *options.resolution;
  if (options.robot_radius)
    c.grid.robot_radius = *options.robot_radius;
  if (options.view)
    c.dxf.view = *options.view;
  if (file_out)
    *file_out = file;
  return c;
}

int run_map_tool(int argc, char** argv, const std::string& name, const std::string& description,
                 bool topology) {
  CLI::App app{description, name};
  std::string dxf, prefix;
  MapOptions options;
  bool explain = false;
  app.add_option("dxf", dxf, "DXF blueprint")->required();
  app.add_option("-o,--output", prefix, "output prefix")->required();
  add_map_options(app, options);
  add_explain_flag(app, explain);
  return run(argc, argv, app, [&] {
    const maps::MapsConfig config = load_maps_config(options);
    maps::check_output_prefix(prefix);
    Progress progress(name, topology ? 5 : 4);
    const auto env = maps::Environment::build(dxf, config, topology, &progress,
                                              explain_on_failure(config, explain));
    progress.advance(1, "writing");
    const auto files =
        maps::write_map_outputs(env, prefix, {.grid = !topology, .topology = topology});
    progress.finish();
    for (const auto& w : env.drawing.warnings)
      std::cerr << "warning: " << dxf << ": " << w << "\n";
    print_inferences(env, config, explain);
    std::cout << dxf << ": " << env.summary() << "; wrote " << files.size() << " files\n";
    return 0;
  });
}

std::filesystem::path shipped_file(const std::filesystem::path& relative) {
  std::error_code ec;
  if (std::filesystem::exists(relative, ec))
    return relative;
  const auto shipped = std::filesystem::path(kDataDir) / relative;
  return std::filesystem::exists(shipped, ec) ? shipped : relative;
}

}  // namespace hycar::cli
