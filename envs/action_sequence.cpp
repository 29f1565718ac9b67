#include "envs/action_sequence.h"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "common/error.h"
#include "common/input_file.h"

namespace codelevel {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Parses a whole cell as a double. Underflow (a denormal such as 1e-320, or a value that rounds to
// zero) is a number; overflow returns +-inf and is reported as non-finite by the caller.
bool parse_number(const std::string& cell, double& out) {
  const char* begin = cell.c_str();
  while (*begin == ' ' || *begin == '\t') ++begin;
  if (*begin == '\0') return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(begin, &end);
  if (end == begin) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  const bool underflow = errno == ERANGE && std::fabs(out) <= DBL_MIN;
  return *end == '\0' && (errno == 0 || underflow || std::isinf(out));
}

}  // namespace

ActionSequence ActionSequence::parse(const std::string& spec,
                                     const std::vector<double>& action_high) {
  ActionSequence seq;
  seq.name_ = spec;
  seq.high_ = action_high;
  if (spec == "zero") return seq;
  if (spec == "sin") {
    seq.kind_ = Kind::kSin;
    return seq;
  }
  seq.kind_ = Kind::kTable;
  // A regular file of at most kMaxInputFileBytes: a named pipe or /dev/zero is refused by name.
  if (!std::filesystem::exists(spec)) {
    throw InputError("cannot read actions file '" + spec + "' (expected zero, sin or a CSV)");
  }
  std::istringstream in(read_input_file(spec, "actions file"));
  const std::size_t width = action_high.size();
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto cells = split_csv_line(line);
    std::vector<double> row(cells.size());
    std::size_t numbers = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) numbers += parse_number(cells[i], row[i]);
    const bool numeric = numbers == cells.size();
    // Only a first line none of whose cells is a number is a header; a typo is an error.
    if (numbers == 0 && lineno == 1) continue;
    const std::string where = spec + ":" + std::to_string(lineno);
    if (cells.size() != width) {
      throw InputError(where + ": " + std::to_string(cells.size()) + " columns, expected " +
                       std::to_string(width) + " (one per action component)");
    }
    if (!numeric) throw InputError(where + ": non-numeric value in '" + line + "'");
    for (std::size_t i = 0; i < width; ++i) {
      if (!std::isfinite(row[i])) {
        throw InputError(where + ": non-finite action in column " + std::to_string(i));
      }
    }
    seq.rows_.push_back(std::move(row));
  }
  if (seq.rows_.empty()) throw InputError("actions file '" + spec + "' has no action rows");
  return seq;
}

std::optional<std::vector<double>> ActionSequence::at(int t) const {
  std::vector<double> a(high_.size(), 0.0);
  switch (kind_) {
    case Kind::kZero:
      return a;
    case Kind::kSin:
      for (std::size_t i = 0; i < a.size(); ++i) {
        a[i] = 0.8 * high_[i] * std::sin(0.05 * t + 0.7 * static_cast<double>(i));
      }
      return a;
    case Kind::kTable:
      if (t >= static_cast<int>(rows_.size())) return std::nullopt;
      return rows_[static_cast<std::size_t>(t)];
  }
  return std::nullopt;
}

}  // namespace codelevel
