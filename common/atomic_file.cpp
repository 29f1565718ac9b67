#include "common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

#include "common/file_write_error.h"

namespace codelevel {
namespace {

// Writes all of `bytes` to `fd`; returns 0 or the errno of the failed write.
int write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

std::string atomic_temporary_path(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

void write_file_atomically(const std::string& given, std::string_view bytes) {
  struct stat st {};
  std::string path = given;
  if (::stat(given.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) {
      // A device, pipe or terminal (/dev/stdout, /dev/full) is written as it is: it cannot be
      // replaced, and must not be.
      const int fd = ::open(given.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd < 0) throw_write_error(given, errno);
      int err = write_all(fd, bytes);
      if (::close(fd) != 0 && err == 0) err = errno;
      if (err != 0) throw_write_error(given, err);
      return;
    }
    // A symlink's target is replaced, not the link.
    std::error_code ec;
    const auto target = std::filesystem::canonical(given, ec);
    if (!ec) path = target.string();
  }
  const std::string tmp = atomic_temporary_path(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw_write_error(given, errno);
  int err = write_all(fd, bytes);
  if (err == 0 && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    throw_write_error(given, err);
  }
}

}  // namespace codelevel
