#include "results/store_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/error.h"

namespace codelevel::results {

std::string store_lock_path(const std::string& store_path) {
  std::error_code ec;
  const auto resolved = std::filesystem::weakly_canonical(store_path, ec);
  return (ec ? store_path : resolved.string()) + ".lock";
}

StoreLock::StoreLock(const std::string& store_path) {
  const std::string path = store_lock_path(store_path);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw InputError("store '" + store_path + "': cannot create lock file '" + path +
                     "': " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError("store '" + store_path + "' is in use by another codelevel process");
  }
}

StoreLock::~StoreLock() {
  if (fd_ >= 0) {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
}

}  // namespace codelevel::results
