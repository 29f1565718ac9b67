// A file written by appending, for logs a reader may follow while they grow (`train`'s
// metrics.csv): every append reaches the file at once and is checked, so a full disk or a
// file-size limit stops the writer with an error instead of leaving a silently truncated file.
#pragma once

#include <string>
#include <string_view>

namespace codelevel {

// Holds the file open for appending for its lifetime.
class AppendFile {
 public:
  // Not open; open() opens it.
  AppendFile() = default;
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  // Opens `path` for appending (created if missing; emptied first with `truncate`); throws
  // FileWriteError naming it (common/file_write_error.h).
  void open(const std::string& path, bool truncate);
  // Appends `bytes` (all of them, or FileWriteError naming the file).
  void append(std::string_view bytes);
  // Flushes the file to disk and closes it; throws FileWriteError naming it on failure.
  void close();

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace codelevel
