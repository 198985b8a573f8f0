#include "hycar/config/program_sections.h"

#include <algorithm>

namespace hycar::config {

const std::vector<std::string>& program_section_names() {
  static const std::vector<std::string> names = {
      "dxf",    "grid",     "topology",        "run",          "world",       "robot",
      "sonar",  "infrared", "laser",           "controller",   "localizer",   "sonar_model",
      "expect", "planner",  "vital",           "functional",   "mission",     "hycar",
      "rawlog", "planning", "obstacle.<name>", "event.<name>", "fault.<name>"};
  return names;
}

void check_program_sections(const ConfigFile& file) {
  std::vector<std::string> known = program_section_names();
  constexpr std::string_view kFamily = ".<name>";
  for (const auto& section : file.sections()) {
    for (const auto& name : program_section_names()) {
      if (!name.ends_with(kFamily))
        continue;
      const std::string prefix = name.substr(0, name.size() - kFamily.size() + 1);
      if (section.size() > prefix.size() && section.starts_with(prefix))
        known.push_back(section);
    }
  }
  file.check_sections(known);
}

}  // namespace hycar::config
