#include "results/results_dir.h"

#include <algorithm>

#include "common/error.h"
#include "results/plain_text.h"

namespace fs = std::filesystem;

namespace codelevel::results {
namespace {

std::string shown(const fs::path& p) { return "'" + escaped_text(p.string()) + "'"; }

}  // namespace

ResultsDir::ResultsDir(const std::string& dir) : path_(dir) {
  std::error_code ec;
  if (!fs::is_directory(path_, ec)) {
    throw InputError("results " + shown(path_) + " is not a directory");
  }
  root_ = fs::canonical(path_, ec);
  if (ec) throw InputError("results " + shown(path_) + ": " + ec.message());
}

void ResultsDir::check_inside(const fs::path& p) const {
  std::error_code ec;
  const fs::path real = fs::canonical(p, ec);
  if (ec) throw InputError("results: cannot resolve " + shown(p) + ": " + ec.message());
  const auto rel = real.lexically_relative(root_);
  if (rel.empty() || *rel.begin() == "..") {
    throw InputError("results: " + shown(p) + " leads outside " + shown(path_) + " (to " +
                     shown(real) + "); a results directory must not link outside itself");
  }
}

std::optional<fs::path> ResultsDir::file(const fs::path& relative) const {
  const fs::path p = path_ / relative;
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(p, ec);
  if (!fs::exists(link)) return std::nullopt;
  check_inside(p);
  if (!fs::is_regular_file(p, ec)) {
    throw InputError("results: " + shown(p) + " is not a regular file");
  }
  return p;
}

std::optional<fs::path> ResultsDir::table(const std::string& name) const {
  const auto gz = file(name + ".gz");
  const auto plain = file(name);
  if (gz && plain) {
    throw InputError("results: both " + shown(*gz) + " and " + shown(*plain) +
                     " exist (ambiguous: keep one)");
  }
  return gz ? gz : plain;
}

std::vector<fs::path> ResultsDir::files_in(const fs::path& relative,
                                           const std::string& extension) const {
  const fs::path d = path_ / relative;
  std::error_code ec;
  if (!fs::is_directory(d, ec)) {
    throw InputError("results " + shown(path_) + " have no " + relative.string() + "/ directory");
  }
  check_inside(d);
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(d)) {
    if (e.path().extension() != extension) continue;
    const std::string name = e.path().filename().string();
    if (const std::string p = plain_text_problem(name); !p.empty()) {
      throw InputError("results: the file name " + shown(e.path()) + " " + p);
    }
    out.push_back(*file(relative / e.path().filename()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace codelevel::results
