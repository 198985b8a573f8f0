#include "hycar/config/schema_registry.h"

namespace hycar::config {

SchemaRegistry& SchemaRegistry::add(const SectionSchemaBase& schema) {
  schemas_.push_back(&schema);
  return *this;
}

SchemaRegistry& SchemaRegistry::add_family(const SectionSchemaBase& schema) {
  families_.push_back(&schema);
  return *this;
}

void SchemaRegistry::check_sections(const ConfigFile& file) const {
  std::vector<std::string> names;
  for (const auto* s : schemas_)
    names.push_back(s->section());
  for (const auto& section : file.sections()) {
    for (const auto* f : families_) {
      const std::string prefix = f->section() + ".";
      if (section.size() > prefix.size() && section.compare(0, prefix.size(), prefix) == 0) {
        names.push_back(section);
      }
    }
  }
  for (const auto* f : families_)
    names.push_back(f->section() + ".<name>");
  file.check_sections(names);
}

void SchemaRegistry::write_reference(
    std::ostream& out,
    const std::function<std::string(const std::string&, const std::string&)>& derived) const {
  std::vector<std::pair<std::string, const SectionSchemaBase*>> all;
  for (const auto* s : schemas_)
    all.emplace_back(s->section(), s);
  for (const auto* f : families_)
    all.emplace_back(f->section() + ".<name>", f);
  for (const auto& [title, s] : all) {
    out << "## [" << title << "]\n\n" << s->description() << "\n\n";
    out << "| key | type | default | unit | allowed | description |\n";
    out << "|---|---|---|---|---|---|\n";
    for (const auto& k : s->keys()) {
      std::string allowed = k.range.describe();
      if (!k.choices.empty()) {
        allowed.clear();
        for (const auto& c : k.choices)
          allowed += (allowed.empty() ? "" : ", ") + c;
      } else if (k.type != ValueType::Int && k.type != ValueType::Double) {
        allowed = "";
      }
      const std::string formula = derived ? derived(title, k.name) : "";
      const std::string def = formula.empty() ? "`" + k.default_text + "`"
                                              : "derived: " + formula + " (`" + k.default_text +
                                                    "` for the paper's robot)";
      out << "| `" << k.name << "` | " << to_string(k.type) << " | " << def << " | " << k.unit
          << " | " << allowed << " | " << k.description << " |\n";
    }
    out << "\n";
  }
}

}  // namespace hycar::config
