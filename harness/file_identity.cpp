#include "harness/file_identity.h"

#include <sys/stat.h>

namespace codelevel::harness {

std::optional<FileIdentity> file_identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileIdentity{st.st_dev, st.st_ino};
}

}  // namespace codelevel::harness
