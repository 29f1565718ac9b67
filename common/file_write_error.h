// The error of a file that could not be written (disk full, file-size limit, I/O error): the
// machine failed, not the input, so the CLI reports it as one line and exits 1 (harness/README.md,
// "Exit statuses"), unlike an InputError (exit 2).
#pragma once

#include <stdexcept>
#include <string>

namespace codelevel {

// "cannot write '<path>': <reason>".
class FileWriteError : public std::runtime_error {
 public:
  explicit FileWriteError(const std::string& what) : std::runtime_error(what) {}
};

// Throws FileWriteError naming `path` and strerror(`error`).
[[noreturn]] void throw_write_error(const std::string& path, int error);

}  // namespace codelevel
