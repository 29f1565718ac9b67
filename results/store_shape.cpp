#include "results/store_shape.h"

#include <map>
#include <set>

#include "results/plain_text.h"
#include "results/store_schema.h"

namespace codelevel::results {
namespace {

// The columns of each table of results/schema.sql (read from an in-memory store built from it).
const std::map<std::string, std::set<std::string>>& our_columns() {
  static const std::map<std::string, std::set<std::string>> columns = [] {
    Db db(":memory:", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    db.exec(store_schema_sql());
    std::map<std::string, std::set<std::string>> out;
    Stmt t(db, "SELECT name FROM sqlite_master WHERE type = 'table'");
    while (t.step()) {
      Stmt c(db, "SELECT name FROM pragma_table_info(?)");
      c.bind(1, t.text(0));
      auto& names = out[t.text(0)];
      while (c.step()) names.insert(c.text(0));
    }
    return out;
  }();
  return columns;
}

std::string q(const std::string& text) { return "'" + escaped_text(text) + "'"; }

}  // namespace

std::string store_shape_problem(const Db& db) {
  Stmt s(db,
         "SELECT type, name FROM main.sqlite_master WHERE type IN ('trigger', 'view') "
         "ORDER BY type, name");
  if (s.step()) {
    if (s.text(0) == "trigger") {
      return "has a trigger " + q(s.text(1)) +
             " (a codelevel store has none; it would run on every write)";
    }
    return "has a view " + q(s.text(1)) + " (a codelevel store has none)";
  }
  for (const auto& [table, known] : our_columns()) {
    Stmt t(db, "SELECT type, wr FROM pragma_table_list WHERE schema = 'main' AND name = ?");
    t.bind(1, table);
    if (t.step() && (t.text(0) != "table" || t.int64(1) != 0)) {
      return "has table " + table + " as " +
             (t.text(0) != "table" ? "a " + t.text(0) + " table" : "a table WITHOUT ROWID") +
             " (a codelevel store's tables are plain ones)";
    }
    Stmt c(db, "SELECT name FROM pragma_table_info(?, 'main') ORDER BY cid");
    c.bind(1, table);
    while (c.step()) {
      if (!known.count(c.text(0))) {
        return "has a column " + q(c.text(0)) + " in table " + table +
               " that a codelevel store has not";
      }
    }
  }
  return "";
}

}  // namespace codelevel::results
