#include "hycar/controller/controller_config.h"

#include <cmath>
#include <cstdio>

#include "hycar/controller/derived_defaults.h"
#include "hycar/core/data_path.h"
#include "hycar/core/input_error.h"

namespace hycar::controller {

namespace {

// [mission] init says how the localizer starts; [localizer] init may repeat it but not contradict
// it, and a known start needs the pose.
void apply_mission_init(const config::ConfigFile& file, const std::string& start_pose,
                        HycarConfig& c) {
  const bool known = c.mission.init == functional::MissionInit::Known;
  const auto wanted = known ? localizer::InitMode::Local : localizer::InitMode::Global;
  if (file.value("localizer", "init") && c.localizer.init != wanted)
    file.fail("localizer", "init",
              std::string("contradicts [mission] init = ") + (known ? "known" : "global"));
  c.localizer.init = wanted;
  c.localizer.enabled = true;
  if (known && c.localizer.init_pose.empty())
    c.localizer.init_pose = start_pose;
  if (known && c.localizer.init_pose.empty())
    file.fail("localizer", "init_pose",
              "[mission] init = known needs the start pose (x y theta_deg)");
}

}  // namespace

HycarConfig HycarConfig::load(const config::ConfigFile& file, const std::filesystem::path& base_dir,
                              const std::string& start_pose) {
  HycarConfig c;
  c.name = file.name();
  const auto map = file.value("world", "map");
  if (!map || map->empty())
    file.fail("world", "map", "the HyCAR controller needs the map the robot is given");
  c.map = resolve_data_path(base_dir, *map);
  c.maps = maps::MapsConfig::load(file);
  c.localizer = localizer::LocalizerOptions::schema().load(file);
  c.sonar_model = localizer::SonarModelOptions::schema().load(file);
  c.planner = deliberative::PlannerOptions::schema().load(file);
  c.vital = vital::VitalOptions::load(file);
  c.functional = functional::FunctionalOptions::schema().load(file);
  c.mission = functional::MissionOptions::schema().load(file);
  c.hycar = HycarOptions::schema().load(file);
  c.hycar.check(file);
  for (const auto& d : derived_defaults()) {
    if (file.value(d.section, d.key))
      c.given.insert(std::string(d.section) + "/" + d.key);
  }
  apply_mission_init(file, start_pose, c);
  try {
    c.localizer.validate();
  } catch (const InputError& e) {
    file.fail(e.where().section, e.where().key, e.problem());
  }
  return c;
}

void HycarConfig::derive(const RobotModel& robot) {
  const RobotScale scale = RobotScale::of(robot, maps.grid.resolution);
  derivation = {"derived from the robot, its sensors and the grid: " + scale.describe()};
  for (const auto& d : derived_defaults()) {
    if (given.count(std::string(d.section) + "/" + d.key))
      continue;
    // To a micrometre (or microsecond): the paper robot's values are then the decimals it was
    // tuned with, not their neighbours in binary.
    const double value = std::round(d.value(scale, *this) * 1e6) / 1e6;
    if (!(value > 0)) {
      throw InputError({.file = name, .section = d.section, .key = d.key},
                       std::string("derives to 0 from the robot (") + d.formula + " with " +
                           scale.describe() + "); set it");
    }
    d.set(*this, value);
    char line[256];
    std::snprintf(line, sizeof line, "[%s] %s = %s = %.6g %s", d.section, d.key, d.formula, value,
                  d.unit);
    derivation.emplace_back(line);
  }
  // VitalOptions::load checked the two as the file gave them; one of them may be derived.
  if (vital.avoid_release_distance < vital.avoid_engage_distance) {
    throw InputError({.file = name, .section = "vital", .key = "avoid_release_distance"},
                     "is smaller than avoid_engage_distance (" +
                         std::to_string(vital.avoid_engage_distance) +
                         " m, with what the robot derives), so the behaviour would let go before "
                         "it took over");
  }
}

void HycarConfig::register_own_sections(config::SchemaRegistry& registry) {
  registry.add(deliberative::PlannerOptions::schema())
      .add(vital::VitalOptions::schema())
      .add(functional::FunctionalOptions::schema())
      .add(functional::MissionOptions::schema())
      .add(HycarOptions::schema());
}

void HycarConfig::write_own_sections(std::ostream& out) const {
  deliberative::PlannerOptions::schema().write(out, planner);
  out << "\n";
  vital::VitalOptions::schema().write(out, vital);
  out << "\n";
  functional::FunctionalOptions::schema().write(out, functional);
  out << "\n";
  functional::MissionOptions::schema().write(out, mission);
  out << "\n";
  HycarOptions::schema().write(out, hycar);
}

}  // namespace hycar::controller
