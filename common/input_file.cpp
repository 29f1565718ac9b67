#include "common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/error.h"

namespace codelevel {

int open_input_fd(const std::string& path, const std::string& named, bool allow_pipe,
                  long long* size_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(named + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw InputError(named + std::strerror(e));
  }
  if (!(S_ISREG(st.st_mode) || (allow_pipe && S_ISFIFO(st.st_mode)))) {
    ::close(fd);
    throw InputError(named + "not a regular file");
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  if (size_bytes != nullptr) *size_bytes = S_ISREG(st.st_mode) ? st.st_size : 0;
  return fd;
}

std::string read_input_file(const std::string& path, const std::string& what, std::size_t limit) {
  const std::string named = what + " '" + path + "': ";
  long long size = 0;  // bytes
  const int fd = open_input_fd(path, named, false, &size);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (static_cast<std::size_t>(size) > limit) {
    throw InputError(named + std::to_string(size) + " bytes, more than the " +
                     std::to_string(limit) + " allowed");
  }
  std::string text;
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(named + std::strerror(errno));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > limit) {
      throw InputError(named + "more than the " + std::to_string(limit) + " bytes allowed");
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace codelevel
