#pragma once

#include <algorithm>
#include <functional>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "hycar/config/config_file.h"
#include "hycar/config/key_spec.h"

namespace hycar::config {

// Conversions shared by every schema; each throws InputError through `file.fail`.
namespace detail {
bool parse_bool(const ConfigFile& file, const std::string& section, const std::string& key,
                const std::string& text);
int parse_int(const ConfigFile& file, const std::string& section, const std::string& key,
              const std::string& text, const Range& range);
double parse_double(const ConfigFile& file, const std::string& section, const std::string& key,
                    const std::string& text, const Range& range);
std::string parse_choice(const ConfigFile& file, const std::string& section, const std::string& key,
                         const std::string& text, const std::vector<std::string>& choices);
std::vector<std::string> parse_list(const std::string& text);
std::string format_double(double v);
std::string format_list(const std::vector<std::string>& v);
void check_keys(const ConfigFile& file, const std::string& section,
                const std::vector<std::string>& known);
}  // namespace detail

// An enum member of an options struct, read as one of named choices. The choice names, listed
// in the key's `choices` in the enum's own order (0, 1, ...), are the only spellings; the struct
// holds the enum, so code switches on it instead of comparing strings at run time.
template <class O>
struct EnumMember {
  void (*set)(O&, int) = nullptr;
  int (*get)(const O&) = nullptr;
};

namespace detail {
template <class O, class E, E O::*Field>
void set_enum(O& o, int i) {
  o.*Field = static_cast<E>(i);
}
template <class O, class E, E O::*Field>
int get_enum(const O& o) {
  return static_cast<int>(o.*Field);
}
}  // namespace detail

// enum_member<&Options::field>() for a Key's member.
template <auto Field>
auto enum_member() {
  return []<class O, class E>(E O::*) {
    return EnumMember<O>{&detail::set_enum<O, E, Field>, &detail::get_enum<O, E, Field>};
  }(Field);
}

// The section-independent face of a schema, for registries that validate whole files and print
// the reference.
class SectionSchemaBase {
 public:
  virtual ~SectionSchemaBase() = default;
  virtual const std::string& section() const = 0;
  virtual const std::string& description() const = 0;
  virtual std::vector<KeySpec> keys() const = 0;
};

// Declares once, for an options struct O, every INI key of its section: name, the member it
// fills (which gives the type), unit, allowed range or choices, and a one-line description. The
// default is the member's initialiser in O, so it too is written once.
template <class O>
class SectionSchema final : public SectionSchemaBase {
 public:
  // One key. Its constructor takes the member (bool, int, double, string, list of strings, or an
  // enum through enum_member) and keeps only the code for that member's type, so that no
  // options struct instantiates conversions for types it does not have.
  struct Key {
    template <class T>
    Key(std::string name_, T O::*member, std::string unit_, Range range_, std::string description_,
        std::vector<std::string> choices_ = {})
        : Key(std::move(name_), std::move(unit_), range_, std::move(description_),
              std::move(choices_)) {
      if constexpr (std::is_same_v<T, bool>) {
        type = ValueType::Bool;
        assign = [member](const ConfigFile& f, const std::string& sec, const Key& k,
                          const std::string& text,
                          O& o) { o.*member = detail::parse_bool(f, sec, k.name, text); };
        format = [member](const Key&, const O& o) -> std::string {
          return o.*member ? "true" : "false";
        };
      } else if constexpr (std::is_same_v<T, int>) {
        type = ValueType::Int;
        assign = [member](const ConfigFile& f, const std::string& sec, const Key& k,
                          const std::string& text,
                          O& o) { o.*member = detail::parse_int(f, sec, k.name, text, k.range); };
        format = [member](const Key&, const O& o) { return std::to_string(o.*member); };
      } else if constexpr (std::is_same_v<T, double>) {
        type = ValueType::Double;
        assign = [member](const ConfigFile& f, const std::string& sec, const Key& k,
                          const std::string& text, O& o) {
          o.*member = detail::parse_double(f, sec, k.name, text, k.range);
        };
        format = [member](const Key&, const O& o) { return detail::format_double(o.*member); };
      } else if constexpr (std::is_same_v<T, std::string>) {
        type = choices.empty() ? ValueType::String : ValueType::Choice;
        assign = [member](const ConfigFile& f, const std::string& sec, const Key& k,
                          const std::string& text, O& o) {
          o.*member =
              k.choices.empty() ? text : detail::parse_choice(f, sec, k.name, text, k.choices);
        };
        format = [member](const Key&, const O& o) { return o.*member; };
      } else {
        static_assert(std::is_same_v<T, std::vector<std::string>>, "unsupported key type");
        type = ValueType::List;
        assign = [member](const ConfigFile&, const std::string&, const Key&,
                          const std::string& text, O& o) { o.*member = detail::parse_list(text); };
        format = [member](const Key&, const O& o) { return detail::format_list(o.*member); };
      }
    }

    Key(std::string name_, EnumMember<O> member, std::string unit_, Range range_,
        std::string description_, std::vector<std::string> choices_)
        : Key(std::move(name_), std::move(unit_), range_, std::move(description_),
              std::move(choices_)) {
      type = ValueType::Choice;
      assign = [member](const ConfigFile& f, const std::string& sec, const Key& k,
                        const std::string& text, O& o) {
        const std::string choice = detail::parse_choice(f, sec, k.name, text, k.choices);
        const auto at = std::find(k.choices.begin(), k.choices.end(), choice);
        member.set(o, static_cast<int>(at - k.choices.begin()));
      };
      format = [member](const Key& k, const O& o) {
        return k.choices.at(static_cast<std::size_t>(member.get(o)));
      };
    }

    std::string name;
    std::string unit;
    Range range;
    std::string description;
    std::vector<std::string> choices;
    ValueType type = ValueType::String;
    std::function<void(const ConfigFile&, const std::string&, const Key&, const std::string&, O&)>
        assign;
    std::function<std::string(const Key&, const O&)> format;

   private:
    Key(std::string name_, std::string unit_, Range range_, std::string description_,
        std::vector<std::string> choices_)
        : name(std::move(name_)),
          unit(std::move(unit_)),
          range(range_),
          description(std::move(description_)),
          choices(std::move(choices_)) {}
  };

  SectionSchema(std::string section, std::string description, std::vector<Key> keys)
      : section_(std::move(section)),
        description_(std::move(description)),
        keys_(std::move(keys)) {}

  const std::string& section() const override { return section_; }
  const std::string& description() const override { return description_; }

  // Defaults overridden by whatever the file sets; unknown keys and bad values throw.
  O load(const ConfigFile& file) const { return load(file, section_); }
  // The same for one member of a family of sections ([obstacle.cart] for schema "obstacle").
  O load(const ConfigFile& file, const std::string& section) const {
    O options{};
    std::vector<std::string> names;
    for (const Key& k : keys_)
      names.push_back(k.name);
    detail::check_keys(file, section, names);
    for (const Key& k : keys_) {
      if (auto text = file.value(section, k.name))
        k.assign(file, section, k, *text, options);
    }
    return options;
  }

  // The effective values as an INI section that `load` reads back to the same options.
  void write(std::ostream& out, const O& options) const { write(out, options, section_); }
  void write(std::ostream& out, const O& options, const std::string& section) const {
    out << "[" << section << "]\n";
    for (const Key& k : keys_) {
      // On a line of its own: MRPT would read a trailing comment as part of the value.
      out << "; " << k.description;
      if (!k.unit.empty())
        out << " [" << k.unit << "]";
      out << "\n" << k.name << " = " << k.format(k, options) << "\n";
    }
  }

  std::vector<KeySpec> keys() const override {
    const O defaults{};
    std::vector<KeySpec> specs;
    for (const Key& k : keys_) {
      specs.push_back({.name = k.name,
                       .type = k.type,
                       .default_text = k.format(k, defaults),
                       .unit = k.unit,
                       .range = k.range,
                       .choices = k.choices,
                       .description = k.description});
    }
    return specs;
  }

 private:
  std::string section_;
  std::string description_;
  std::vector<Key> keys_;
};

}  // namespace hycar::config
