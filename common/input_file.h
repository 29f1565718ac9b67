// Reading a small text file a user names (a study file, an equivalence file, a data file): it
// must be a regular file and at most a bound in size, so a named pipe, a device (/dev/zero) or a
// directory is an error naming it instead of a hang or an unbounded read.
#pragma once

#include <cstddef>
#include <string>

namespace codelevel {

// The default bound of read_input_file: 16 MiB, thousands of times the largest study file.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{16} << 20;

// Opens `path` for reading and returns its descriptor (the caller closes it). It opens without
// blocking, so a named pipe nobody writes cannot hang it, then restores blocking reads. Throws
// InputError "<named><reason>" unless it is a regular file or, with `allow_pipe`, a pipe.
// `size_bytes`, if given, receives its size (bytes; 0 for a pipe).
int open_input_fd(const std::string& path, const std::string& named, bool allow_pipe,
                  long long* size_bytes = nullptr);

// The bytes of the regular file at `path`. Throws InputError "<what> '<path>': <reason>" if it
// does not exist, is not a regular file, cannot be read, or holds more than `limit` bytes.
std::string read_input_file(const std::string& path, const std::string& what,
                            std::size_t limit = kMaxInputFileBytes);

}  // namespace codelevel
