#include "common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/error.h"

namespace codelevel {

std::string read_input_file(const std::string& path, const std::string& what, std::size_t limit) {
  const std::string named = what + " '" + path + "': ";
  // O_NONBLOCK: opening a named pipe nobody writes returns at once; fstat then refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(named + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(named + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw InputError(named + "not a regular file");
  if (static_cast<std::size_t>(st.st_size) > limit) {
    throw InputError(named + std::to_string(st.st_size) + " bytes, more than the " +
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
