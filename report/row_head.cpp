#include "report/row_head.h"

#include <algorithm>

#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

std::vector<std::string> row_grid_keys(const StudyReport& r) {
  std::vector<std::string> keys;
  if (r.results->study.design) return keys;
  for (const TableRow& row : r.rows) {
    for (const auto& [key, value] : row.grid) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
  }
  return keys;
}

std::vector<std::string> row_head_columns(const StudyReport& r,
                                          const std::vector<std::string>& keys) {
  if (keys.empty()) return {row_header_label(r.results->study)};
  std::vector<std::string> columns{algorithm_column_label()};
  columns.insert(columns.end(), keys.begin(), keys.end());
  return columns;
}

std::vector<std::string> row_head_texts(const TableRow& row, const std::vector<std::string>& keys) {
  if (keys.empty()) return {row.label};
  std::vector<std::string> cells{algo_display_name(row.algo)};
  for (const std::string& key : keys) {
    const auto it = std::find_if(row.grid.begin(), row.grid.end(),
                                 [&](const auto& kv) { return kv.first == key; });
    cells.push_back(it == row.grid.end() ? "-" : it->second);
  }
  return cells;
}

}  // namespace codelevel::report
