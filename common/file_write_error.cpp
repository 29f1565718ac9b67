#include "common/file_write_error.h"

#include <cstring>

namespace codelevel {

void throw_write_error(const std::string& path, int error) {
  throw FileWriteError("cannot write '" + path + "': " + std::strerror(error));
}

}  // namespace codelevel
