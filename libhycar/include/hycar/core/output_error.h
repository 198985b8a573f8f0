#pragma once

#include "hycar/core/input_error.h"

namespace hycar {

// Bad input of one kind: the place outputs go cannot take them (a directory that is missing,
// not writable or not readable, a full disk). It is the user's to fix, like any InputError, and
// reported the same way, but unlike a bad scenario it is no property of one run: a batch stops
// at the first one instead of failing every remaining run on the same disk.
class OutputError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace hycar
