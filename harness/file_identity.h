// The identity of a file (device and inode), to notice that a path no longer names the file a
// process opened (deleted, or replaced by another file).
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>

namespace codelevel::harness {

// Device and inode of a file.
struct FileIdentity {
  dev_t device = 0;  // st_dev
  ino_t inode = 0;   // st_ino
  bool operator==(const FileIdentity&) const = default;
};

// The identity of the file `path` names now (symlinks followed), or nullopt if there is none.
std::optional<FileIdentity> file_identity(const std::string& path);

}  // namespace codelevel::harness
