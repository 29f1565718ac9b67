#include "report/cell_key.h"

#include <cmath>
#include <cstdlib>

#include "common/error.h"
#include "harness/study_points.h"

namespace codelevel::report {

namespace {

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) {
    return s.substr(1, s.size() - 2);
  }
  return s;
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

CellKey parse_cell(const std::string& cell) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = cell.find('/', start);
    parts.push_back(cell.substr(start, slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  if (parts.size() < 2 || parts[0].empty() || parts[1].empty()) {
    throw InputError("malformed cell name '" + cell + "' (expected '<algo>/<env>[/key=value...]')");
  }
  CellKey key{parts[0], parts[1], {}};
  for (std::size_t i = 2; i < parts.size(); ++i) {
    const std::size_t eq = parts[i].find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("malformed cell name '" + cell + "': grid part '" + parts[i] +
                       "' is not key=value");
    }
    key.grid.emplace_back(parts[i].substr(0, eq), unquote(parts[i].substr(eq + 1)));
  }
  return key;
}

std::string cell_string(const CellKey& key) {
  std::string s = key.algo + "/" + key.env;
  for (const auto& [k, v] : key.grid) s += "/" + k + "=" + v;
  return s;
}

std::string grid_label(const CellKey& key) {
  std::string s;
  for (const auto& [k, v] : key.grid) s += (s.empty() ? "" : ", ") + k + "=" + v;
  return s;
}

bool grid_value_equal(const std::string& a, const std::string& b) {
  const std::string ua = unquote(a), ub = unquote(b);
  double x = 0.0, y = 0.0;
  if (parse_number(ua, x) && parse_number(ub, y)) {
    return x == y || std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y));
  }
  return ua == ub;
}

bool same_cell(const CellKey& a, const CellKey& b) {
  if (a.algo != b.algo || a.env != b.env || a.grid.size() != b.grid.size()) return false;
  for (std::size_t i = 0; i < a.grid.size(); ++i) {
    if (a.grid[i].first != b.grid[i].first) return false;
    if (!grid_value_equal(a.grid[i].second, b.grid[i].second)) return false;
  }
  return true;
}

std::vector<CellKey> expected_cells(const StudyDefinition& study) {
  const std::vector<harness::StudyPoint> points = harness::study_points(study);
  std::vector<CellKey> cells;
  for (const std::string& algo : study.algos) {
    for (const std::string& env : study.envs) {
      for (const auto& p : points) cells.push_back(CellKey{algo, env, p});
    }
  }
  return cells;
}

}  // namespace codelevel::report
