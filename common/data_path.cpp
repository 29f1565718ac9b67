#include "common/data_path.h"

#include <cstdlib>

namespace codelevel {

std::string data_path(const std::string& relative) {
  const char* env = std::getenv("CODELEVEL_DATA_DIR");
  std::string root = (env != nullptr && *env != '\0') ? env : CODELEVEL_DATA_DIR;
  return root + "/" + relative;
}

}  // namespace codelevel
