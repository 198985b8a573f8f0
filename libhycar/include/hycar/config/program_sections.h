#pragma once

#include <string>
#include <vector>

#include "hycar/config/config_file.h"

namespace hycar::config {

// The names of every section the hycar program's files may hold ([run], [robot], ...,
// [obstacle.<name>] for a family), known here by name alone: a map tool, which reads only
// [dxf], [grid] and [topology], still names a misspelt section ("[gird]") in a scenario file
// without linking the layers that read the rest. A test holds the list to the program's own
// registry (`hycar config --reference`).
const std::vector<std::string>& program_section_names();

// InputError naming the first section of `file` that is none of program_section_names(), with
// the nearest valid name.
void check_program_sections(const ConfigFile& file);

}  // namespace hycar::config
