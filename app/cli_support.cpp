#include "cli_support.h"

#include "hycar/deliberative/planner_options.h"
#include "hycar/experiment/experiment_scenario.h"
#include "hycar/experiment/planning_experiment.h"
#include "hycar/localizer/rawlog_options.h"

namespace hycar::cli {

config::SchemaRegistry all_sections() {
  config::SchemaRegistry registry;
  experiment::ExperimentScenario::register_sections(registry);
  registry.add(localizer::RawlogOptions::schema());
  registry.add(experiment::PlanningOptions::schema());
  return registry;
}

bool describes_a_run(const config::ConfigFile& file) {
  bool run = false;
  for (const auto& section : file.sections()) {
    if (section == "rawlog" || section == "planning")
      return false;
    run = run || (section != "dxf" && section != "grid" && section != "topology");
  }
  return run;
}

void write_effective_config(const std::string& path, std::ostream& out) {
  if (!path.empty() && describes_a_run(config::ConfigFile::load(path))) {
    experiment::ExperimentScenario::load(path).write(out);
    return;
  }
  MapOptions options;
  options.config = path;
  load_checked_maps_config(options).write(out);
}

maps::MapsConfig load_checked_maps_config(const MapOptions& options, config::ConfigFile* file_out) {
  const config::SchemaRegistry sections = all_sections();
  return load_maps_config(options, file_out, &sections);
}

}  // namespace hycar::cli
