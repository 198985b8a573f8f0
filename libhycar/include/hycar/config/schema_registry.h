#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/config/section_schema.h"

namespace hycar::config {

// The sections a program understands. It rejects files with sections it does not know (naming
// the nearest) and prints the configuration reference from the schemas themselves.
class SchemaRegistry {
 public:
  SchemaRegistry& add(const SectionSchemaBase& schema);
  // A family of sections: [name.anything] (one per obstacle, say), all read by `schema`.
  SchemaRegistry& add_family(const SectionSchemaBase& schema);

  void check_sections(const ConfigFile& file) const;
  // Markdown, one table per section. `derived`, given a section and a key, returns the formula
  // its default follows from, or "" for a fixed default.
  void write_reference(
      std::ostream& out,
      const std::function<std::string(const std::string&, const std::string&)>& derived = {}) const;
  const std::vector<const SectionSchemaBase*>& schemas() const { return schemas_; }

 private:
  std::vector<const SectionSchemaBase*> schemas_;
  std::vector<const SectionSchemaBase*> families_;
};

}  // namespace hycar::config
