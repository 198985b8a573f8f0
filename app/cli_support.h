#pragma once

#include "hycar/config/config_file.h"
#include "hycar/config/schema_registry.h"
#include "map_cli.h"

namespace hycar::cli {

// Every section the hycar program understands, for validating whole files: the scenario's, the
// rawlog localization's and the planning experiment's, above the map tools' layer.
config::SchemaRegistry all_sections();

// load_maps_config, with the file's section names checked against all_sections().
maps::MapsConfig load_checked_maps_config(const MapOptions& options,
                                          config::ConfigFile* file_out = nullptr);

}  // namespace hycar::cli
