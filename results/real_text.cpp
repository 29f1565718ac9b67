#include "results/real_text.h"

#include <cmath>
#include <cstdlib>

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

std::string stored_real_text(const Stmt& s, int c) {
  const int type = sqlite3_column_type(s.get(), c);
  if (type == SQLITE_NULL) return "NULL";
  if (type != SQLITE_TEXT) return real_text(s.real(c));
  const std::string t = s.text(c);
  double v = 0;
  if (parse_exact_number(t, v)) return real_text(v);
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return !t.empty() && end == t.c_str() + t.size() ? real_text(v) : "text '" + t + "'";
}

}  // namespace codelevel::results
