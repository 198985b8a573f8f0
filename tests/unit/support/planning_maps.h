#pragma once

#include <memory>
#include <string>

#include "hycar/config/config_file.h"
#include "hycar/deliberative/planning_map.h"
#include "hycar/maps/environment.h"
#include "support/paths.h"

namespace hycar::test {

// The planning map of the drawing `dxf` under the configuration file `config` (none when empty),
// both paths relative to the source tree, with the drawing's labels.
inline std::shared_ptr<const deliberative::PlanningMap> planning_map(
    const std::string& dxf, const std::string& config = {}) {
  const auto file =
      config.empty() ? config::ConfigFile() : config::ConfigFile::load(kSourceDir / config);
  const auto env = std::make_shared<const maps::Environment>(
      maps::Environment::build(kSourceDir / dxf, maps::MapsConfig::load(file), true));
  return std::make_shared<const deliberative::PlanningMap>(env);
}

// The Trinity arena's planning map at default settings, built once for the whole executable.
inline const std::shared_ptr<const deliberative::PlanningMap>& trinity_planning_map() {
  static const auto map = planning_map("maps/trinity.dxf");
  return map;
}

}  // namespace hycar::test
