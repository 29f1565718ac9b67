// Error type for bad user input (unknown ids, malformed files, impossible values). The CLI prints
// its message as one line and exits non-zero; nothing stored is modified.
#pragma once

#include <stdexcept>
#include <string>

namespace codelevel {

// A user-facing error whose message names the offending input.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace codelevel
