#pragma once

#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/config/schema_registry.h"
#include "hycar/controller/hycar_options.h"
#include "hycar/core/robot_model.h"
#include "hycar/deliberative/planner_options.h"
#include "hycar/functional/functional_options.h"
#include "hycar/localizer/localizer_options.h"
#include "hycar/localizer/sonar_model_options.h"
#include "hycar/maps/maps_config.h"
#include "hycar/vital/vital_options.h"

namespace hycar::controller {

// Everything the HyCAR controller reads of a configuration: the map it is given and how to
// build its views, the localizer, the three layers, the mission and the controller's clock.
struct HycarConfig {
  std::string name;           // the file (or text) it came from, for messages
  std::filesystem::path map;  // the blueprint, resolved
  maps::MapsConfig maps;
  localizer::LocalizerOptions localizer;
  localizer::SonarModelOptions sonar_model;
  deliberative::PlannerOptions planner;
  vital::VitalOptions vital;
  functional::FunctionalOptions functional;
  functional::MissionOptions mission;
  HycarOptions hycar;
  // The keys of derived_defaults() the file set ("vital/target_speed"): derive leaves those.
  std::set<std::string> given;
  // What derive computed, one line per key ("[vital] target_speed = v = 0.1 m/s"), after a line
  // with the robot's scale; empty before derive.
  std::vector<std::string> derivation;

  // Reads the sections the controller uses and ignores the rest (the host has checked the whole
  // file). `base_dir` resolves a relative map path. [mission] init sets the localizer's start;
  // a known start without [localizer] init_pose takes `start_pose` ("x y theta_deg", the
  // robot's start as the host knows it), if given. Throws InputError naming file, section, key.
  static HycarConfig load(const config::ConfigFile& file, const std::filesystem::path& base_dir,
                          const std::string& start_pose = "");
  // Sets every key of derived_defaults() that the file left unset from the robot, its sensors
  // and the grid (see derived_defaults.h), and records how in `derivation`. Throws InputError
  // naming the key when a formula gives no usable value (a robot without range sensors has no
  // reach to trust).
  void derive(const RobotModel& robot);
  // The sections only the controller reads: [planner], [vital], [functional], [mission], [hycar].
  static void register_own_sections(config::SchemaRegistry& registry);
  // Those sections' effective values.
  void write_own_sections(std::ostream& out) const;
};

}  // namespace hycar::controller
