#include "hycar/core/input_error.h"

namespace hycar {
namespace {

std::string format(const InputLocation& w, const std::string& problem) {
  std::string where = w.file;
  if (w.line > 0)
    where.append(":").append(std::to_string(w.line));
  std::string inner;
  auto add = [&inner](const std::string& part) {
    if (part.empty())
      return;
    if (!inner.empty())
      inner.push_back(' ');
    inner.append(part);
  };
  if (!w.section.empty())
    add("[" + w.section + "]");
  add(w.key);
  add(w.entity);
  if (!inner.empty()) {
    if (!where.empty())
      where.append(": ");
    where.append(inner);
  }
  return where.empty() ? problem : where + ": " + problem;
}

}  // namespace

InputError::InputError(InputLocation where, const std::string& problem)
    : std::runtime_error(format(where, problem)), where_(std::move(where)), problem_(problem) {}

InputError InputError::in_file(const std::string& file) const {
  if (!where_.file.empty())
    return *this;
  InputLocation where = where_;
  where.file = file;
  return InputError(where, problem_);
}

}  // namespace hycar
