#include "results/real_text.h"

#include <cmath>
#include <limits>

#include "results/csv_text.h"

namespace codelevel::results {

void bind_real(Stmt& s, int i, double v) {
  if (std::isnan(v)) {
    s.bind(i, exact_number(v));
  } else {
    s.bind(i, v);
  }
}

std::string real_text(double v) { return exact_number(v == 0.0 ? 0.0 : v); }

double stored_real(const Stmt& s, int c) {
  if (sqlite3_column_type(s.get(), c) != SQLITE_TEXT) return s.real(c);
  const std::string t = s.text(c);
  double v = 0;
  return parse_exact_number(t, v) ? v : std::numeric_limits<double>::quiet_NaN();
}

std::string stored_real_text(const Stmt& s, int c) {
  if (sqlite3_column_type(s.get(), c) == SQLITE_NULL) return "NULL";
  return real_text(stored_real(s, c));
}

}  // namespace codelevel::results
