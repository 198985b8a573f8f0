#include "hycar/experiment/experiment_scenario.h"

#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"

namespace hycar::experiment {

void ExperimentScenario::register_sections(config::SchemaRegistry& registry) {
  simrob3d::Scenario::register_sections(registry);
  registry.add(localizer::LocalizerOptions::schema()).add(localizer::SonarModelOptions::schema());
}

ExperimentScenario ExperimentScenario::load(const std::filesystem::path& path) {
  const auto file = config::ConfigFile::load(path);
  config::SchemaRegistry registry;
  register_sections(registry);
  registry.check_sections(file);
  ExperimentScenario sc;
  sc.sim = simrob3d::Scenario::from_file(file, path);
  sc.localizer = localizer::LocalizerOptions::schema().load(file);
  sc.sonar_model = localizer::SonarModelOptions::schema().load(file);
  // The cross-key checks, reported at the offending line of this file.
  try {
    sc.sonar_model.validate();
    if (sc.localizer.enabled)
      sc.localizer.validate();
  } catch (const InputError& e) {
    file.fail(e.where().section, e.where().key, e.problem());
  }
  return sc;
}

void ExperimentScenario::write(std::ostream& out) const {
  sim.write(out);
  out << "\n";
  localizer::LocalizerOptions::schema().write(out, localizer);
  out << "\n";
  localizer::SonarModelOptions::schema().write(out, sonar_model);
}

}  // namespace hycar::experiment
