#include "results/foreign_fields.h"

#include <cmath>

#include "common/error.h"

namespace codelevel::results {

std::string foreign_at(const CsvTable& t, std::size_t record) {
  return t.source + ":" + std::to_string(t.lines[record]);
}

int first_foreign_column(const CsvTable& t, const std::vector<std::string>& names) {
  int found = -1;
  for (const std::string& n : names) {
    const int c = t.column(n, false);
    if (c < 0) continue;
    if (found >= 0) {  // two names of one field: which of them holds it is anyone's guess
      throw InputError(t.source + ": the header has both '" + t.header[found] + "' and '" + n +
                       "' (one field, two columns)");
    }
    found = c;
  }
  return found;
}

int required_foreign_column(const CsvTable& t, const std::vector<std::string>& names) {
  const int c = first_foreign_column(t, names);
  if (c >= 0) return c;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "'" : " or '") + n + "'";
  throw InputError(t.source + ": no column " + list);
}

double finite_foreign_field(const CsvTable& t, std::size_t record, int column, const char* what) {
  double v = 0.0;
  const std::string& text = t.records[record][column];
  if (!parse_exact_number(text, v) || !std::isfinite(v)) {
    throw InputError(foreign_at(t, record) + ": " + what + " '" + text +
                     "' is not a finite number");
  }
  return v;
}

std::int64_t count_foreign_field(const CsvTable& t, std::size_t record, int column,
                                 const char* what) {
  const double v = finite_foreign_field(t, record, column, what);
  if (v < 1 || v != std::floor(v) || v > 1e15) {
    throw InputError(foreign_at(t, record) + ": " + what + " '" + t.records[record][column] +
                     "' is not a whole number >= 1");
  }
  return static_cast<std::int64_t>(v);
}

bool empty_foreign_field(const std::string& text) {
  return text.empty() || text == "nan" || text == "NaN";
}

}  // namespace codelevel::results
