#pragma once

#include <ostream>
#include <string>

#include "hycar/config/config_file.h"
#include "hycar/config/schema_registry.h"
#include "map_cli.h"

namespace hycar::cli {

// Every section the hycar program understands, for validating whole files: the scenario's, the
// rawlog localization's and the planning experiment's, above the map tools' layer.
config::SchemaRegistry all_sections();

// Whether the file describes a simulated run (any section beyond the map tools' [dxf], [grid]
// and [topology]), and not a rawlog localization or a planning experiment.
bool describes_a_run(const config::ConfigFile& file);

// hycar config --config: the file checked against every section it may hold and printed with
// its defaults filled in. A run's file is printed as its run's config.ini is, the derived
// values with their formulas; any other file as the map tools read it.
void write_effective_config(const std::string& path, std::ostream& out);

// load_maps_config, with the file's section names checked against all_sections().
maps::MapsConfig load_checked_maps_config(const MapOptions& options,
                                          config::ConfigFile* file_out = nullptr);

}  // namespace hycar::cli
