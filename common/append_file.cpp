#include "common/append_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include "common/file_write_error.h"

namespace codelevel {

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::open(const std::string& path, bool truncate) {
  if (fd_ >= 0) ::close(fd_);
  path_ = path;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (truncate ? O_TRUNC : 0),
               0666);
  if (fd_ < 0) throw_write_error(path, errno);
}

void AppendFile::append(std::string_view bytes) {
  if (fd_ < 0) throw_write_error(path_, EBADF);
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_write_error(path_, errno);
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AppendFile::close() {
  if (fd_ < 0) return;
  int err = ::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS ? errno : 0;
  if (::close(fd_) != 0 && err == 0) err = errno;
  fd_ = -1;
  if (err != 0) throw_write_error(path_, err);
}

}  // namespace codelevel
