#include "hycar/experiment/experiment_scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hycar/abi/abi_frame.h"
#include "hycar/config/config_file.h"
#include "hycar/core/input_error.h"
#include "simrob3d/robot_info.h"

namespace hycar::experiment {

void ExperimentScenario::register_sections(config::SchemaRegistry& registry) {
  simrob3d::Scenario::register_sections(registry);
  registry.add(localizer::LocalizerOptions::schema())
      .add(localizer::SonarModelOptions::schema())
      .add(ExpectOptions::schema());
  controller::HycarConfig::register_own_sections(registry);
}

namespace {

bool has_section(const config::ConfigFile& file, const std::string& name) {
  const auto sections = file.sections();
  return std::find(sections.begin(), sections.end(), name) != sections.end();
}

// The HyCAR controller drives when built in, or as a plug-in that is given a mission. Its
// sections in a scenario it does not drive would be ignored, so they are refused.
// The robot as the controller will be told of it when the run starts.
RobotModel robot_model(const simrob3d::Scenario& sim) {
  std::vector<SR3_SensorInfo> infos;
  for (const auto& s : sim.sensors())
    infos.push_back(s.info());
  return abi::robot_from_abi(simrob3d::robot_info(sim, infos, "", 0, false));
}

bool drives_hycar(const config::ConfigFile& file, const simrob3d::Scenario& sim) {
  if (sim.controller.type == simrob3d::ControllerType::Hycar)
    return true;
  if (sim.controller.type == simrob3d::ControllerType::Plugin && has_section(file, "mission"))
    return true;
  for (const char* own : {"mission", "vital", "functional", "hycar", "planner"}) {
    if (has_section(file, own))
      file.fail(own, "",
                "only the HyCAR controller reads this section: set [controller] type = hycar");
  }
  return false;
}

}  // namespace

ExperimentScenario ExperimentScenario::load(const std::filesystem::path& path) {
  const auto file = config::ConfigFile::load(path);
  config::SchemaRegistry registry;
  register_sections(registry);
  registry.check_sections(file);
  ExperimentScenario sc;
  sc.sim = simrob3d::Scenario::from_file(file, path);
  sc.localizer = localizer::LocalizerOptions::schema().load(file);
  sc.sonar_model = localizer::SonarModelOptions::schema().load(file);
  sc.expect = Expectation::load(file);
  if (drives_hycar(file, sc.sim)) {
    const auto& r = sc.sim.robot;
    char start[96];
    std::snprintf(start, sizeof start, "%.6g %.6g %.6g", r.start_x, r.start_y, r.start_theta_deg);
    sc.hycar = controller::HycarConfig::load(file, path.parent_path(), start);
    sc.hycar->derive(robot_model(sc.sim));
    // The grid the simulator's map tools show is the controller's.
    sc.sim.maps.grid.robot_radius = sc.hycar->maps.grid.robot_radius;
    sc.localizer = sc.hycar->localizer;
  }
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

ExperimentScenario ExperimentScenario::for_run(int index) const {
  ExperimentScenario run = *this;
  if (run.hycar)
    run.hycar->mission = hycar->mission.for_run(index);
  return run;
}

ScoringOptions ExperimentScenario::scoring() const {
  ScoringOptions s{localizer.correct_xy, localizer.correct_heading_deg * M_PI / 180,
                   localizer.found_cycles};
  for (const auto& f : sim.faults)
    s.faults.push_back({f.name, f.onset, f.end});
  return s;
}

void ExperimentScenario::write(std::ostream& out) const {
  if (hycar && hycar->derivation.size() > 1) {
    // Before the sections: MRPT reads a comment after a value as part of it.
    for (const auto& line : hycar->derivation)
      out << "; " << line << "\n";
    out << "\n";
  }
  sim.write(out);
  out << "\n";
  localizer::LocalizerOptions::schema().write(out, localizer);
  out << "\n";
  localizer::SonarModelOptions::schema().write(out, sonar_model);
  if (hycar) {
    out << "\n";
    hycar->write_own_sections(out);
  }
  if (expect) {
    out << "\n";
    expect->write(out);
  }
}

}  // namespace hycar::experiment
