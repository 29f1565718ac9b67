#include "results/store_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <vector>

#include "common/error.h"

namespace codelevel::results {
namespace {

// The byte of the store file that the identity lock covers: far past SQLite's lock bytes (at 1
// GiB) and past any file a store grows to.
constexpr off_t kIdentityLockByte = off_t{1} << 62;

// Keeps a descriptor of a store file open until the process ends: a refused lock must not close
// it, since that would drop the POSIX locks SQLite may hold on the file in this process.
void keep_open(int fd) {
  static std::mutex mu;
  static std::vector<int> kept;
  const std::lock_guard g(mu);
  kept.push_back(fd);
}

}  // namespace

std::string store_lock_path(const std::string& store_path) {
  std::error_code ec;
  const auto resolved = std::filesystem::weakly_canonical(store_path, ec);
  return (ec ? store_path : resolved.string()) + ".lock";
}

StoreLock::StoreLock(const std::string& store_path) : store_path_(store_path) {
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
  try {
    lock_store_file();
  } catch (...) {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

void StoreLock::lock_store_file() {
  if (file_fd_ >= 0) return;
  // A store this process cannot open for writing cannot be written through this name either
  // (Store::open_existing refuses it); there is nothing to lock then.
  const int fd = ::open(store_path_.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return;
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  lock.l_start = kIdentityLockByte;
  lock.l_len = 1;
  if (::fcntl(fd, F_OFD_SETLK, &lock) != 0) {
    const int err = errno;
    keep_open(fd);
    if (err == EACCES || err == EAGAIN) {
      throw InputError("store '" + store_path_ +
                       "' is in use by another codelevel process (through another name of the "
                       "same file, e.g. a hard link)");
    }
    throw InputError("store '" + store_path_ + "': cannot lock it: " + std::strerror(err));
  }
  file_fd_ = fd;
}

StoreLock::~StoreLock() {
  if (file_fd_ >= 0) ::close(file_fd_);
  if (fd_ >= 0) {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
}

}  // namespace codelevel::results
