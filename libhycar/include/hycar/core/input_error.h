#pragma once

#include <stdexcept>
#include <string>

namespace hycar {

// Where a piece of user input lives, as precisely as the reader knows it. Empty fields and a
// zero line are "unknown" and left out of the message.
struct InputLocation {
  std::string file{};
  std::string section{};
  std::string key{};
  int line = 0;
  std::string entity{};
};

// The one exception family for bad user input (files, INI keys and values, poses, goals).
// `what()` is the single line the executables print before exiting with status 2; anything
// else that escapes is an internal failure (status 1).
class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& problem);

  const InputLocation& where() const noexcept { return where_; }
  const std::string& problem() const noexcept { return problem_; }

  // This error, naming `file` when it names no file yet: a check that only a later input can
  // make (a pose against the map) is still reported against the file the value came from.
  InputError in_file(const std::string& file) const;

 private:
  InputLocation where_;
  std::string problem_;
};

}  // namespace hycar
