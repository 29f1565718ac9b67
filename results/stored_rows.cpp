#include "results/stored_rows.h"

#include <cstdio>
#include <cstring>
#include <optional>
#include <set>

#include "results/store_connection.h"

namespace codelevel::results {
namespace {

// Reads the rows of `sql` (bound to run_id and the iteration limit) into a table.
StoredTable read_table(const Db& db, const std::string& name, const std::string& sql,
                       const std::string& run_id, int iterations) {
  StoredTable t;
  t.name = name;
  Stmt s(db, sql);
  s.bind_all(run_id, iterations);
  for (int c = 0; c < s.columns(); ++c) t.columns.push_back(sqlite3_column_name(s.get(), c));
  while (s.step()) {
    std::vector<StoredValue> row(static_cast<std::size_t>(s.columns()));
    for (int c = 0; c < s.columns(); ++c) {
      StoredValue& v = row[static_cast<std::size_t>(c)];
      v.type = sqlite3_column_type(s.get(), c);
      if (v.type == SQLITE_INTEGER) v.integer = s.int64(c);
      if (v.type == SQLITE_FLOAT) v.real = s.real(c);
      if (v.type == SQLITE_TEXT || v.type == SQLITE_BLOB) v.text = s.text(c);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

bool same(const StoredValue& a, const StoredValue& b) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case SQLITE_NULL:
      return true;
    case SQLITE_INTEGER:
      return a.integer == b.integer;
    case SQLITE_FLOAT:
      return std::memcmp(&a.real, &b.real, sizeof(double)) == 0;  // bits: 0.0 differs from -0.0
    default:
      return a.text == b.text;
  }
}

// The rows of `t` whose first column (the iteration) is `iteration`.
std::vector<const std::vector<StoredValue>*> rows_of(const StoredTable& t, int iteration) {
  std::vector<const std::vector<StoredValue>*> out;
  for (const auto& r : t.rows) {
    if (!r.empty() && r[0].type == SQLITE_INTEGER && r[0].integer == iteration) out.push_back(&r);
  }
  return out;
}

// "diagnostics[batch='train']" / "episodes[idx=4]" / "iterations": a row's name in a difference.
std::string row_label(const StoredTable& t, const std::vector<StoredValue>& row) {
  if (t.name == "iterations" || row.size() < 2) return t.name;
  return t.name + "[" + t.columns[1] + "=" + format_stored_value(row[1]) + "]";
}

// Compares the rows of one table in one iteration into `out`; false at the first difference.
// Recomputed episodes below `first_idx` and stored NULLs are not stored (counted in not_stored).
bool compare_table(const StoredTable& stored, const StoredTable& recomputed, int iteration,
                   std::int64_t first_idx, RowComparison& out) {
  const auto a = rows_of(stored, iteration);
  auto b = rows_of(recomputed, iteration);
  if (stored.name == "episodes") {
    // Below the contiguous tail only some episodes are stored (exported results: the truncated
    // ones); the others are not stored.
    std::set<std::int64_t> kept;
    for (const auto* r : a) {
      if ((*r)[1].integer < first_idx) kept.insert((*r)[1].integer);
    }
    std::erase_if(b, [&](const std::vector<StoredValue>* r) {
      const std::int64_t i = (*r)[1].integer;
      const bool absent = i < first_idx && !kept.contains(i);
      if (absent) out.not_stored += static_cast<std::int64_t>(r->size());
      return absent;
    });
  }
  const std::string at = "iteration " + std::to_string(iteration) + ": ";
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const auto& ra = *a[i];
    const auto& rb = *b[i];
    for (std::size_t c = 0; c < ra.size() && c < rb.size(); ++c) {
      if (ra[c].type == SQLITE_NULL && rb[c].type != SQLITE_NULL) {
        ++out.not_stored;
        continue;
      }
      if (!same(ra[c], rb[c])) {
        // A differing key (batch, idx) means the rows are out of step: name the table only.
        const bool key = c == 1 && stored.name != "iterations";
        out.difference = at + (key ? stored.name : row_label(stored, ra)) + "." +
                         stored.columns[c] + " stored " + format_stored_value(ra[c]) +
                         ", recomputed " + format_stored_value(rb[c]);
        return false;
      }
      ++out.compared;
    }
  }
  if (a.size() != b.size()) {
    const auto& extra = a.size() > b.size() ? *a[b.size()] : *b[a.size()];
    out.difference = at + std::to_string(a.size()) + " " + stored.name + " row(s) stored, " +
                     std::to_string(b.size()) +
                     " recomputed (first unmatched: " + row_label(stored, extra) + ")";
    return false;
  }
  return true;
}

}  // namespace

StoredRows read_stored_rows(const Store& store, const std::string& run_id, int iterations) {
  const Db& db = store_connection(store);
  StoredRows r;
  r.iterations = read_table(db, "iterations",
                            "SELECT iteration, env_steps, mean_return, episodes, policy_loss, "
                            "value_loss, entropy, mean_std, policy_lr, value_lr, kl_bound, "
                            "trpo_accepted_step FROM iterations WHERE run_id = ? AND iteration < ? "
                            "ORDER BY iteration",
                            run_id, iterations);
  r.diagnostics = read_table(db, "diagnostics",
                             "SELECT iteration, batch, mean_kl, max_kl, max_ratio FROM diagnostics "
                             "WHERE run_id = ? AND iteration < ? ORDER BY iteration, batch",
                             run_id, iterations);
  r.episodes = read_table(db, "episodes",
                          "SELECT iteration, idx, length, return, truncated FROM episodes "
                          "WHERE run_id = ? AND iteration < ? ORDER BY idx",
                          run_id, iterations);
  // The start of the contiguous tail of stored episodes (0 for a sweep's own runs).
  Stmt idx(db, "SELECT idx FROM episodes WHERE run_id = ? ORDER BY idx DESC");
  idx.bind(1, run_id);
  std::optional<std::int64_t> tail;
  while (idx.step()) {
    const std::int64_t i = idx.int64(0);
    if (tail && i != *tail - 1) break;
    tail = i;
  }
  r.first_episode_idx = tail.value_or(0);
  return r;
}

std::string format_stored_value(const StoredValue& v) {
  switch (v.type) {
    case SQLITE_NULL:
      return "NULL";
    case SQLITE_INTEGER:
      return std::to_string(v.integer);
    case SQLITE_FLOAT: {
      char buf[40];
      std::snprintf(buf, sizeof(buf), "%a", v.real);
      return buf;
    }
    default:
      return "'" + v.text + "'";
  }
}

RowComparison compare_stored_rows(const StoredRows& stored, const StoredRows& recomputed,
                                  int iterations) {
  RowComparison out;
  for (int i = 0; i < iterations; ++i) {
    for (const auto& [a, b] : {std::pair{&stored.iterations, &recomputed.iterations},
                               std::pair{&stored.diagnostics, &recomputed.diagnostics},
                               std::pair{&stored.episodes, &recomputed.episodes}}) {
      if (!compare_table(*a, *b, i, stored.first_episode_idx, out)) return out;
    }
  }
  return out;
}

}  // namespace codelevel::results
