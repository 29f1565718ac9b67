#include "results/store_format.h"

namespace codelevel::results {
namespace {

// True if the file's runs table has the cpu_seconds column (a format-2 store has not).
bool runs_have_cpu_seconds(const Db& db) {
  Stmt s(db, "SELECT count(*) FROM pragma_table_info('runs', 'main') WHERE name = 'cpu_seconds'");
  return s.step() && s.int64(0) > 0;
}

}  // namespace

bool readable_store_format(const std::string& format) {
  return format == kStoreFormat || format == kStoreFormat2;
}

void adapt_store_format(const Db& db, const std::string& format, bool writable) {
  if (format != kStoreFormat2) return;
  if (!writable) {
    // Unqualified names resolve in the temp schema first, so every reader's `runs` is this view.
    if (!runs_have_cpu_seconds(db)) {
      db.exec("CREATE TEMP VIEW runs AS SELECT *, NULL AS cpu_seconds FROM main.runs");
    }
    return;
  }
  Transaction tx(db);
  {
    // Another writer may have upgraded it since `format` was read.
    Stmt f(db, "SELECT value FROM meta WHERE key = 'format'");
    if (!f.step() || f.text(0) != kStoreFormat2) return;
  }
  if (!runs_have_cpu_seconds(db)) db.exec("ALTER TABLE runs ADD COLUMN cpu_seconds REAL");
  Stmt s(db, "UPDATE meta SET value = ? WHERE key = 'format'");
  s.bind(1, std::string(kStoreFormat)).run();
  tx.commit();
}

}  // namespace codelevel::results
