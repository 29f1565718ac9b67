// Writing a file whole or not at all, so that a reader never sees it half-written and a failed
// write (disk full, `ulimit -f`, I/O error) leaves no partial file: the bytes go to a temporary
// file beside it, "<path>.tmp-<pid>", which is flushed to disk and renamed over `path`, every step
// checked.
#pragma once

#include <string>
#include <string_view>

namespace codelevel {

// Writes `bytes` to `path` atomically (write, fsync, close, rename, each checked; a symlink's
// target is replaced; a device or pipe such as /dev/stdout is written directly). On failure the
// temporary file is removed, an earlier `path` is left as it was, and FileWriteError
// "cannot write '<path>': <strerror>" is thrown (common/file_write_error.h).
void write_file_atomically(const std::string& path, std::string_view bytes);

// The temporary name write_file_atomically writes `path` under: "<path>.tmp-<pid>".
std::string atomic_temporary_path(const std::string& path);

}  // namespace codelevel
