// A results directory as `codelevel import` reads it: every file it opens is a regular file
// inside the directory (after following symlinks: a link that leads outside is refused), and a
// table present both as X.csv.gz and X.csv is ambiguous and refused.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace codelevel::results {

// The files of one results directory.
class ResultsDir {
 public:
  // Opens `dir`; throws InputError unless it is a directory.
  explicit ResultsDir(const std::string& dir);

  // The directory as given (for messages).
  const std::filesystem::path& path() const { return path_; }

  // DIR/<relative> if it exists (std::nullopt if not); throws InputError naming it if it is not
  // a regular file or resolves to a place outside the directory.
  std::optional<std::filesystem::path> file(const std::filesystem::path& relative) const;

  // The table `name` ("runs.csv"): DIR/name.gz or DIR/name (std::nullopt if neither exists);
  // throws InputError if both exist or the file is refused as file() refuses it.
  std::optional<std::filesystem::path> table(const std::string& name) const;

  // The entries of the subdirectory `relative` ending in `extension`, sorted, each checked as
  // file() checks it; throws InputError if the subdirectory is missing or leads outside.
  std::vector<std::filesystem::path> files_in(const std::filesystem::path& relative,
                                              const std::string& extension) const;

 private:
  // Throws InputError unless `p` resolves to a place inside the directory.
  void check_inside(const std::filesystem::path& p) const;

  std::filesystem::path path_;  // as given
  std::filesystem::path root_;  // canonical
};

}  // namespace codelevel::results
