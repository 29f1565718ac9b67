#include "results/output_directory.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <set>

#include "common/error.h"
#include "common/file_write_error.h"

namespace fs = std::filesystem;

namespace codelevel::results {
namespace {

// The files of a results directory (reference/results/README.md), each also gzip-compressed.
const std::set<std::string>& result_files() {
  static const std::set<std::string> files = [] {
    std::set<std::string> out;
    for (const char* f : {"runs.csv", "study_runs.csv", "iterations.csv", "episodes.csv",
                          "diagnostics.csv", "timing.csv"}) {
      out.insert(f);
      out.insert(std::string(f) + ".gz");
    }
    return out;
  }();
  return files;
}

// Its subdirectories: the definitions, the configurations, and the reports made from it
// (scripts/regenerate-reports.sh writes DIR/report/).
const std::set<std::string>& result_directories() {
  static const std::set<std::string> dirs = {"studies", "configs", "report"};
  return dirs;
}

// True if `inner` is `outer` or lies below it (both absolute and normal).
bool within(const fs::path& inner, const fs::path& outer) {
  const fs::path rel = inner.lexically_relative(outer);
  return !rel.empty() && *rel.begin() != "..";
}

// A new directory "<base>-XXXXXX" with the permissions a plain mkdir would give it.
fs::path unique_directory(const std::string& base) {
  std::string name = base + "-XXXXXX";
  if (::mkdtemp(name.data()) == nullptr) throw_write_error(base + "-XXXXXX", errno);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(name.c_str(), 0777 & ~mask);
  return name;
}

// Flushes a directory's entries to disk (best effort: the swap itself is already atomic).
void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// Puts the directory `partial` at `out`, where a directory exists: exchanged in one step, so
// `out` always names one of them; the earlier content ends up under a name this call owns, which
// is returned for removal.
fs::path swap_in(const fs::path& partial, const fs::path& out) {
  if (::renameat2(AT_FDCWD, partial.c_str(), AT_FDCWD, out.c_str(), RENAME_EXCHANGE) == 0) {
    return partial;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) throw_write_error(out, errno);
  // A file system without RENAME_EXCHANGE: the earlier directory moves to a name of ours first,
  // so for an instant nothing is at `out`.
  const fs::path old = unique_directory(out.string() + ".old");
  if (std::rename(out.c_str(), old.c_str()) != 0) {
    const int err = errno;
    ::rmdir(old.c_str());
    throw_write_error(out, err);
  }
  if (std::rename(partial.c_str(), out.c_str()) != 0) {
    const int err = errno;
    std::rename(old.c_str(), out.c_str());
    throw_write_error(out, err);
  }
  return old;
}

}  // namespace

fs::path output_directory_path(const std::string& out_dir, const std::string& option) {
  if (out_dir.empty()) throw InputError(option + " must name a directory");
  fs::path p = fs::path(out_dir).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  if (p.empty() || p == p.root_path() || p.filename() == "." || p.filename() == "..") {
    throw InputError(option + " '" + out_dir +
                     "' must name a directory of its own (it is replaced whole), not the root, "
                     "'.' or '..'");
  }
  return p;
}

void check_replaceable_output(const std::string& out_dir, const std::string& option) {
  const fs::path p = output_directory_path(out_dir, option);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(p, ec))) return;
  const auto refuse = [&](const std::string& why) {
    throw InputError(option + " '" + out_dir + "' " + why +
                     "; it would be replaced whole, so give a new or empty directory (or an "
                     "earlier export or conversion)");
  };
  if (!fs::is_directory(p, ec)) refuse("is not a directory");
  std::set<std::string> names;
  for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const bool file = result_files().count(name) > 0 && it->is_regular_file(ec);
    const bool dir =
        result_directories().count(name) > 0 && it->is_directory(ec) && !it->is_symlink(ec);
    if (!file && !dir) refuse("holds '" + name + "', which is not part of a results directory");
    names.insert(name);
  }
  if (ec) refuse("cannot be listed (" + ec.message() + ")");
  if (names.empty()) return;
  for (const std::string need : {"runs.csv", "study_runs.csv"}) {
    if (!names.count(need) && !names.count(need + ".gz")) {
      refuse("is not an earlier results directory (it has no " + need + ")");
    }
  }
  if (!names.count("studies")) refuse("is not an earlier results directory (it has no studies/)");
}

void check_output_outside_store(const std::string& out_dir, const std::string& store_path,
                                const std::string& option) {
  const fs::path p = output_directory_path(out_dir, option);
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(fs::absolute(p, ec), ec);
  const fs::path store = fs::weakly_canonical(fs::absolute(store_path, ec), ec);
  const auto refuse = [&](const std::string& why) {
    throw InputError(option + " '" + out_dir + "' " + why + " '" + store_path +
                     "'; give a directory apart from the store");
  };
  if (out == store) refuse("is the store");
  if (within(store, out)) refuse("holds the store");
  if (within(out, store)) refuse("lies inside the path of the store");
  struct stat st {};
  if (::stat(store_path.c_str(), &st) != 0 || !fs::is_directory(p, ec)) return;
  for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
    struct stat entry {};
    if (::lstat(it->path().c_str(), &entry) == 0 && entry.st_dev == st.st_dev &&
        entry.st_ino == st.st_ino) {
      refuse("holds '" + it->path().string() + "', a hard link to the store");
    }
  }
}

void replace_directory(const std::string& out_dir,
                       const std::function<void(const fs::path& partial)>& fill) {
  check_replaceable_output(out_dir);
  const fs::path out = output_directory_path(out_dir);
  std::error_code ec;
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path(), ec);
  const fs::path partial = unique_directory(out.string() + ".partial");
  try {
    fs::create_directories(partial / "studies", ec);
    if (ec) throw_write_error((partial / "studies").string(), ec.value());
    fill(partial);
    fs::path old;
    if (fs::exists(fs::symlink_status(out, ec))) {
      old = swap_in(partial, out);
    } else if (std::rename(partial.c_str(), out.c_str()) != 0) {
      throw_write_error(out, errno);
    }
    sync_directory(out.parent_path());
    if (!old.empty()) fs::remove_all(old, ec);
  } catch (...) {
    if (fs::exists(fs::symlink_status(partial, ec))) fs::remove_all(partial, ec);
    throw;
  }
}

}  // namespace codelevel::results
