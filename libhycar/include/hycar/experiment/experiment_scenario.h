#pragma once

#include <filesystem>
#include <optional>
#include <ostream>

#include "hycar/config/schema_registry.h"
#include "hycar/controller/controller_config.h"
#include "hycar/experiment/expectation.h"
#include "hycar/experiment/localization_score.h"
#include "hycar/localizer/localizer_options.h"
#include "hycar/localizer/sonar_model_options.h"
#include "simrob3d/scenario.h"

namespace hycar::experiment {

// A scenario file as the experiments read it: what SimRob3D simulates, plus what rides along on
// the robot's side of the controller boundary and is scored ([localizer], [sonar_model]). The
// simulator reads only its own part.
struct ExperimentScenario {
  simrob3d::Scenario sim;
  localizer::LocalizerOptions localizer;
  localizer::SonarModelOptions sonar_model;
  // When the HyCAR controller drives ([controller] type = hycar, or a plug-in given a
  // [mission]): everything it reads. Its localizer options are then `localizer` too.
  std::optional<controller::HycarConfig> hycar;
  // [expect]: the outcome its runs must reach, when it states one.
  std::optional<Expectation> expect;

  // Throws InputError naming the file, section and key for anything wrong.
  static ExperimentScenario load(const std::filesystem::path& path);
  static void register_sections(config::SchemaRegistry& registry);
  // The effective configuration: the simulator's sections, then the localizer's.
  void write(std::ostream& out) const;
  // The scenario of run `index` of a batch: the same but for a one_per_run mission, whose goal
  // the index picks. What config.ini and the controller then see is that run's mission.
  ExperimentScenario for_run(int index) const;
  // How its localizer is scored: the [localizer] thresholds and the run's faults.
  ScoringOptions scoring() const;
};

}  // namespace hycar::experiment
